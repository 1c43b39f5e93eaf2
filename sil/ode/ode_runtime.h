// ODE library initialization: dInitODE2 once per process (dCloseODE at exit), and the per-thread
// data ODE needs in every thread that steps a world.
#pragma once

namespace biped::sim::ode {

// Idempotent and thread-safe; call before creating any ODE object in the calling thread.
void ensureOdeInitialized();

}  // namespace biped::sim::ode
