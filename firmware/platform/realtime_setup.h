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

// The command sender thread (--command-send thread): on the loop's CPU and, with request_fifo,
// at the loop's own SCHED_FIFO priority, so it neither preempts a tick nor waits behind the
// receive thread; it runs when the tick ends. Returns what it got, for the start-up line.
std::string setupCommandThread(pthread_t thread, bool request_fifo, int cpu, int loop_priority = 80);

// LCM's own threads: LCM 1.3's UDP multicast provider reads its socket on a thread of its own,
// created inside lcm_subscribe with ordinary scheduling, and the receive thread only sees what
// that thread has read. Under load it was starved: a soak at load 7-8 lost 286 states to UDP
// receive-buffer overflows. Every thread of the process other than the main (loop) thread and
// the named receive, telemetry and command threads (the setup functions above name them) gets the receive thread's CPU and, with request_fifo, its SCHED_FIFO priority. Call it
// after those. Returns what it did.
std::string setupLibraryThreads(bool request_fifo, int cpu, int loop_priority = 80);

}  // namespace biped
