// Asks for SCHED_FIFO, mlockall and CPU affinity, and reports plainly which of them it got.
#pragma once

#include <string>

namespace biped {

struct RealtimeReport {
  bool fifo = false, locked = false, pinned = false;
  std::string text;
};

RealtimeReport setupRealtime(bool request_fifo_and_lock, int cpu, int priority = 80);

}  // namespace biped
