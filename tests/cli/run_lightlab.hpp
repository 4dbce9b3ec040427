#pragma once

// The real `lightlab` binary run as a user runs it (LIGHTLAB_BINARY, set by
// the test target), for the command-line tests of tests/cli and tests/video.

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <sys/wait.h>

namespace lightlab::cli_test {

struct RunResult {
  int exitCode = -1;
  std::string output;  // stdout and stderr together
};

/// `lightlab ARGUMENTS` with no display (the headless renderer needs none).
inline RunResult run(const std::string& arguments) {
  const std::string command = std::string("env -u DISPLAY '") + LIGHTLAB_BINARY + "' " + arguments + " 2>&1";
  RunResult result;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) {
    return result;
  }
  char buffer[4096];
  while (std::size_t n = std::fread(buffer, 1, sizeof buffer, pipe)) {
    result.output.append(buffer, n);
  }
  const int status = pclose(pipe);
  result.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

/// A file's whole content.
inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace lightlab::cli_test
