// Reading JSON in the tools and sil/ (gain tables, warm starts): nlohmann-json. The firmware
// stays free of it, as of every heap-allocating library (the layering test checks); the reports'
// writer stays common/json_writer.h, whose %.17g numbers keep the stored tables' bytes.
#pragma once

#include <fstream>
#include <string>

// GCC 12 at -O2 reports a "potential null pointer dereference" inside nlohmann's own code.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wnull-dereference"
#include <nlohmann/json.hpp>
#pragma GCC diagnostic pop

namespace biped::json {

// Reads and parses a whole file; false with a message naming the file if it cannot.
inline bool readFile(const std::string& path, nlohmann::json& out, std::string& error) {
  std::ifstream in(path);
  if (!in) {
    error = "cannot open " + path;
    return false;
  }
  try {
    out = nlohmann::json::parse(in);
  } catch (const nlohmann::json::parse_error& e) {
    error = path + ": " + e.what();
    return false;
  }
  return true;
}

}  // namespace biped::json
