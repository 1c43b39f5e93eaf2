// Reads a whole LCM event log (lcm-logger's format, as lcm-record writes it) into memory.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace biped::replay {

struct LogEvent {
  std::string channel;
  std::int64_t timestamp_us = 0;  // the recorder's reception time
  std::vector<std::uint8_t> data;
};

// False with a message when the file cannot be opened or holds no event.
bool readLcmLog(const std::string& path, std::vector<LogEvent>& events, std::string& error);

}  // namespace biped::replay
