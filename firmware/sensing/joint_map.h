// The map between the model's stance/swing coordinates and the physical joints: which motor and
// encoder a model coordinate is, for a given stance leg. Shared by the firmware and the plants.
#pragma once

#include "sensing/sensed_state.h"
#include "model/coordinates.h"

namespace biped {

inline int physicalIndex(int model_coord, Leg stance) {
  const bool left_stance = stance == kLeftLeg;
  switch (model_coord) {
    case kStanceHip: return left_stance ? kLeftHipJoint : kRightHipJoint;
    case kStanceKnee: return left_stance ? kLeftKneeJoint : kRightKneeJoint;
    case kSwingHip: return left_stance ? kRightHipJoint : kLeftHipJoint;
    case kSwingKnee: return left_stance ? kRightKneeJoint : kLeftKneeJoint;
    case kShoulder: return kShoulderJoint;
    default: return kElbowJoint;
  }
}

}  // namespace biped
