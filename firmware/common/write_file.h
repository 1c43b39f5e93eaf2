// Writing output files so that a failure is never silent: the parent folders are created, and
// opening, writing and closing are checked. Shared by the firmware process and the tools.
#pragma once

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <system_error>

namespace biped {

// Creates the folders above path (none needed: true). False with a message.
inline bool makeParentFolders(const std::string& path, std::string& error) {
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  if (parent.empty()) return true;
  std::error_code ec;
  std::filesystem::create_directories(parent, ec);
  if (ec) {
    error = "cannot create folder " + parent.string() + ": " + ec.message();
    return false;
  }
  return true;
}

// Opens path for writing (parent folders created). False with a message.
inline bool openForWriting(std::ofstream& out, const std::string& path, std::string& error) {
  if (!makeParentFolders(path, error)) return false;
  errno = 0;
  out.open(path, std::ios::out | std::ios::trunc);
  if (!out) {
    error = "cannot open " + path + " for writing" +
            (errno != 0 ? std::string(": ") + std::strerror(errno) : std::string());
    return false;
  }
  return true;
}

// Flushes and closes a stream opened with openForWriting; false with a message if any write failed.
inline bool finishWriting(std::ofstream& out, const std::string& path, std::string& error) {
  out.close();
  if (!out) {
    error = "writing " + path + " failed (disk full or file system error?)";
    return false;
  }
  return true;
}

inline bool writeTextFile(const std::string& path, const std::string& text, std::string& error) {
  std::ofstream out;
  if (!openForWriting(out, path, error)) return false;
  out << text;
  return finishWriting(out, path, error);
}

}  // namespace biped
