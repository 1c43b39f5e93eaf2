// Asks for SCHED_FIFO, mlockall and CPU affinity, and reports plainly which of them it got.
#pragma once

#include <pthread.h>

#include <string>

namespace biped {

struct RealtimeReport {
  bool fifo = false, locked = false, pinned = false;
  std::string text;
};

RealtimeReport setupRealtime(bool request_fifo_and_lock, int cpu, int priority = 80);

// The LCM receive thread: on the loop's CPU (when pinned) and, with request_fifo, SCHED_FIFO one
// below the loop. Without it, ordinary load on that core delays states by tens of ms (a soak under
// load saw 28 safe-mode entries, 12% of states superseded and 73 lost in the socket buffer).
// Returns what it got, for the start-up line.
std::string setupReceiveThread(pthread_t thread, bool request_fifo, int cpu, int loop_priority = 80);

// The telemetry thread: ordinary scheduling (below the loop and the receive thread), on the loop's
// CPU when pinned, so the firmware's publishing never lands on a core given to other real-time
// work (in the SIL, the plant's).
std::string setupTelemetryThread(pthread_t thread, int cpu);

}  // namespace biped
