// Writes the pinned single-support robot as URDF, from the one parameter table.
#pragma once

#include <ostream>

namespace biped::urdf {

// A fixed base at the stance toe, 7 revolute joints (axes along y; z up, x forward), and the
// payload as its own point-mass link at the hand.
void writeUrdf(std::ostream& out, double payload_kg);

}  // namespace biped::urdf
