// Runs a tool as a shell command, for tests of its exit codes and output.
#pragma once

#include <sys/wait.h>

#include <cstdio>
#include <string>

namespace biped::test {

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
