// A small streaming JSON writer for the tools' reports (numbers round-trip exactly).
#pragma once

#include <cmath>
#include <cstdio>
#include <ostream>
#include <string>

namespace biped::json {

inline std::string number(double v) {
  if (!std::isfinite(v)) return "null";
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

inline std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\t':
        out += "\\t";
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04x", c);
          out += buf;
        } else {
          out += c;
        }
    }
  }
  return out + "\"";
}

// Writes "[a, b, ...]" from anything indexable with size().
template <typename Vec>
std::string array(const Vec& v) {
  std::string out = "[";
  for (long i = 0; i < static_cast<long>(v.size()); ++i) {
    if (i) out += ", ";
    out += number(static_cast<double>(v[i]));
  }
  return out + "]";
}

}  // namespace biped::json
