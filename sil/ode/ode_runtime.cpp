#include "ode/ode_runtime.h"

#include <ode/ode.h>

#include <stdexcept>

namespace biped::sim::ode {
namespace {

// Constructed on first use (thread-safe static initialization), closed at process exit.
struct OdeLibrary {
  OdeLibrary() {
    if (dInitODE2(0) == 0) throw std::runtime_error("dInitODE2 failed");
  }
  ~OdeLibrary() { dCloseODE(); }
  OdeLibrary(const OdeLibrary&) = delete;
  OdeLibrary& operator=(const OdeLibrary&) = delete;
};

}  // namespace

void ensureOdeInitialized() {
  static OdeLibrary library;
  // Per thread; repeated calls with the same flags are no-ops. Only the basic data is needed:
  // the plant does its own (point-on-plane) collision and never uses ODE's collision spaces.
  thread_local const bool thread_ready = dAllocateODEDataForThread(dAllocateFlagBasicData) != 0;
  if (!thread_ready) throw std::runtime_error("dAllocateODEDataForThread failed");
}

}  // namespace biped::sim::ode
