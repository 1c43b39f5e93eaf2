// Reads numbers out of the tools' JSON by key, for tests (flat documents, no nesting needed).
#pragma once

#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

namespace biped::test {

// The number or array of numbers stored under "key"; empty when the key is absent.
inline std::vector<double> jsonNumbers(const std::string& doc, const std::string& key) {
  std::vector<double> out;
  const std::string needle = "\"" + key + "\":";
  std::size_t pos = doc.find(needle);
  if (pos == std::string::npos) return out;
  pos += needle.size();
  while (pos < doc.size() && doc[pos] == ' ') ++pos;
  const bool is_array = pos < doc.size() && doc[pos] == '[';
  if (is_array) ++pos;
  const char* p = doc.c_str() + pos;
  while (*p) {
    while (*p == ' ' || *p == ',' || *p == '\n') ++p;
    if (*p == ']' || *p == '}' || *p == '\0') break;
    char* end = nullptr;
    const double v = std::strtod(p, &end);
    if (end == p) break;
    out.push_back(v);
    p = end;
    if (!is_array) break;
  }
  return out;
}

struct CommandResult {
  int exit_code;
  std::string output;  // standard output
};

inline CommandResult runCommand(const std::string& command) {
  CommandResult r{-1, ""};
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return r;
  char buf[4096];
  std::size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, pipe)) > 0) r.output.append(buf, n);
  const int status = pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

}  // namespace biped::test
