#include "log/lcm_log_reader.h"

#include <lcm/eventlog.h>

#include <cerrno>
#include <cstring>

namespace biped::replay {

bool readLcmLog(const std::string& path, std::vector<LogEvent>& events, std::string& error) {
  errno = 0;
  lcm_eventlog_t* log = lcm_eventlog_create(path.c_str(), "r");
  if (log == nullptr) {
    error = "cannot open " + path + (errno != 0 ? std::string(": ") + std::strerror(errno) : std::string());
    return false;
  }
  events.clear();
  for (lcm_eventlog_event_t* e = lcm_eventlog_read_next_event(log); e != nullptr;
       e = lcm_eventlog_read_next_event(log)) {
    LogEvent ev;
    ev.channel.assign(e->channel, static_cast<std::size_t>(e->channellen));
    ev.timestamp_us = e->timestamp;
    const auto* d = static_cast<const std::uint8_t*>(e->data);
    ev.data.assign(d, d + e->datalen);
    events.push_back(std::move(ev));
    lcm_eventlog_free_event(e);
  }
  lcm_eventlog_destroy(log);
  if (events.empty()) {
    error = path + " holds no LCM event (not an LCM log, or empty)";
    return false;
  }
  return true;
}

}  // namespace biped::replay
