#include "viewer/frame_log.hpp"

#include <chrono>
#include <cstdlib>
#include <iostream>

namespace lightlab {

FrameLog FrameLog::fromEnvironment() {
  FrameLog log;
  const char* path = std::getenv("LIGHTLAB_FRAME_LOG");
  if (path == nullptr || *path == '\0') {
    return log;
  }
  log.m_file.reset(std::fopen(path, "a"));
  if (!log.m_file) {
    std::cerr << "lightlab: LIGHTLAB_FRAME_LOG: cannot open " << path << " for appending\n";
  }
  return log;
}

void FrameLog::frameDrawn() {
  if (!m_file) {
    return;
  }
  const auto now = std::chrono::steady_clock::now().time_since_epoch();
  std::fprintf(m_file.get(), "%.6f\n", std::chrono::duration<double>(now).count());
  std::fflush(m_file.get());  // a reader looks while the viewer runs
}

}  // namespace lightlab
