#include "app/realtime_setup.h"

#include <pthread.h>
#include <sched.h>
#include <sys/mman.h>

#include <sys/prctl.h>

#include <cerrno>
#include <cstring>

namespace biped {
namespace {

cpu_set_t onlyCpu(int cpu) {
  cpu_set_t set;
  CPU_ZERO(&set);
  CPU_SET(cpu, &set);
  return set;
}

}  // namespace

RealtimeReport setupRealtime(bool request, int cpu, int priority) {
  RealtimeReport r;
  // The default 50 us timer slack of normal threads would add itself to every wake-up.
  prctl(PR_SET_TIMERSLACK, 1UL, 0UL, 0UL, 0UL);
  if (cpu >= 0) {
    const cpu_set_t set = onlyCpu(cpu);
    r.pinned = sched_setaffinity(0, sizeof set, &set) == 0;
    r.text += r.pinned ? "pinned to CPU " + std::to_string(cpu) : "CPU " + std::to_string(cpu) + " affinity refused (" + std::strerror(errno) + ")";
  } else {
    r.text += "not pinned";
  }
  if (request) {
    sched_param p{};
    p.sched_priority = priority;
    r.fifo = pthread_setschedparam(pthread_self(), SCHED_FIFO, &p) == 0;
    r.text += r.fifo ? ", SCHED_FIFO priority " + std::to_string(priority) : ", SCHED_FIFO refused (needs CAP_SYS_NICE or root)";
    r.locked = mlockall(MCL_CURRENT | MCL_FUTURE) == 0;
    r.text += r.locked ? ", memory locked" : std::string(", mlockall refused (") + std::strerror(errno) + ")";
  } else {
    r.text += ", default scheduling (no --rt)";
  }
  return r;
}

std::string setupReceiveThread(pthread_t thread, bool request_fifo, int cpu, int loop_priority) {
  std::string text = "receive thread";
  if (cpu >= 0) {
    const cpu_set_t set = onlyCpu(cpu);
    const int rc = pthread_setaffinity_np(thread, sizeof set, &set);
    text += rc == 0 ? " on CPU " + std::to_string(cpu) : " CPU affinity refused (" + std::string(std::strerror(rc)) + ")";
  }
  if (request_fifo) {
    sched_param p{};
    p.sched_priority = loop_priority - 1;
    const int rc = pthread_setschedparam(thread, SCHED_FIFO, &p);
    text += rc == 0 ? " SCHED_FIFO priority " + std::to_string(p.sched_priority)
                    : " SCHED_FIFO refused (" + std::string(std::strerror(rc)) + ")";
  } else {
    text += " default scheduling";
  }
  return text;
}

std::string setupTelemetryThread(pthread_t thread, int cpu) {
  if (cpu < 0) return "telemetry thread default scheduling";
  const cpu_set_t set = onlyCpu(cpu);
  const int rc = pthread_setaffinity_np(thread, sizeof set, &set);
  return rc == 0 ? "telemetry thread on CPU " + std::to_string(cpu) + " default scheduling"
                 : "telemetry thread CPU affinity refused (" + std::string(std::strerror(rc)) + ")";
}

}  // namespace biped
