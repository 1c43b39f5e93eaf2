#include "platform/realtime_setup.h"

#include <dirent.h>
#include <pthread.h>
#include <sched.h>
#include <sys/mman.h>
#include <sys/prctl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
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

constexpr const char* kReceiveThreadName = "fw-receive";
constexpr const char* kTelemetryThreadName = "fw-telemetry";
constexpr const char* kCommandThreadName = "fw-command";

namespace {

// Pins a named thread to cpu and, with request_fifo, gives it SCHED_FIFO priority; says what it got.
std::string placeThread(pthread_t thread, const char* name, const char* label, bool request_fifo, int cpu, int priority) {
  pthread_setname_np(thread, name);
  std::string text = label;
  if (cpu >= 0) {
    const cpu_set_t set = onlyCpu(cpu);
    const int rc = pthread_setaffinity_np(thread, sizeof set, &set);
    text += rc == 0 ? " on CPU " + std::to_string(cpu) : " CPU affinity refused (" + std::string(std::strerror(rc)) + ")";
  }
  if (request_fifo) {
    sched_param p{};
    p.sched_priority = priority;
    const int rc = pthread_setschedparam(thread, SCHED_FIFO, &p);
    text += rc == 0 ? " SCHED_FIFO priority " + std::to_string(priority) : " SCHED_FIFO refused (" + std::string(std::strerror(rc)) + ")";
  } else {
    text += " default scheduling";
  }
  return text;
}

}  // namespace

std::string setupReceiveThread(pthread_t thread, bool request_fifo, int cpu, int loop_priority) {
  return placeThread(thread, kReceiveThreadName, "receive thread", request_fifo, cpu, loop_priority - 1);
}

std::string setupCommandThread(pthread_t thread, bool request_fifo, int cpu, int loop_priority) {
  return placeThread(thread, kCommandThreadName, "command sender thread", request_fifo, cpu, loop_priority);
}

std::string setupTelemetryThread(pthread_t thread, int cpu) {
  pthread_setname_np(thread, kTelemetryThreadName);
  if (cpu < 0) return "telemetry thread default scheduling";
  const cpu_set_t set = onlyCpu(cpu);
  const int rc = pthread_setaffinity_np(thread, sizeof set, &set);
  return rc == 0 ? "telemetry thread on CPU " + std::to_string(cpu) + " default scheduling"
                 : "telemetry thread CPU affinity refused (" + std::string(std::strerror(rc)) + ")";
}

std::string setupLibraryThreads(bool request_fifo, int cpu, int loop_priority) {
  DIR* tasks = opendir("/proc/self/task");
  if (tasks == nullptr) return "LCM threads not found (/proc/self/task)";
  const pid_t main_tid = getpid();
  int found = 0, set = 0;
  while (const dirent* e = readdir(tasks)) {
    const pid_t tid = static_cast<pid_t>(std::atoi(e->d_name));
    if (tid <= 0 || tid == main_tid) continue;
    char path[64], name[32] = {};
    std::snprintf(path, sizeof path, "/proc/self/task/%d/comm", static_cast<int>(tid));
    if (FILE* f = std::fopen(path, "r")) {
      if (std::fgets(name, sizeof name, f) == nullptr) name[0] = '\0';
      std::fclose(f);
    }
    name[std::strcspn(name, "\n")] = '\0';
    if (std::strcmp(name, kReceiveThreadName) == 0 || std::strcmp(name, kTelemetryThreadName) == 0 ||
        std::strcmp(name, kCommandThreadName) == 0)
      continue;
    ++found;
    bool ok = true;
    if (cpu >= 0) {
      const cpu_set_t one = onlyCpu(cpu);
      ok = sched_setaffinity(tid, sizeof one, &one) == 0;
    }
    if (request_fifo) {
      sched_param p{};
      p.sched_priority = loop_priority - 1;
      ok = sched_setscheduler(tid, SCHED_FIFO, &p) == 0 && ok;
    }
    set += ok;
  }
  closedir(tasks);
  std::string text = std::to_string(found) + " LCM thread(s)";
  if (found == 0) return text;
  if (cpu >= 0) text += " on CPU " + std::to_string(cpu);
  text += request_fifo ? " SCHED_FIFO priority " + std::to_string(loop_priority - 1) : " default scheduling";
  if (set < found) text += " (" + std::to_string(found - set) + " refused)";
  return text;
}

}  // namespace biped
