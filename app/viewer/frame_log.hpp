#pragma once

// When LIGHTLAB_FRAME_LOG names a file, the viewer appends one line per
// frame it draws: the time the frame was finished, in seconds of the
// monotonic clock (CLOCK_MONOTONIC, as Python's time.monotonic()). For
// bench/viewer_frames.py, which measures frames per second while a slider
// is dragged; nothing is written otherwise.

#include <cstdio>
#include <memory>

namespace lightlab {

class FrameLog {
 public:
  /// The log LIGHTLAB_FRAME_LOG asks for, or an inactive one.
  static FrameLog fromEnvironment();

  /// Records that a frame was just finished (swapped).
  void frameDrawn();

 private:
  struct Close {
    void operator()(std::FILE* f) const { std::fclose(f); }
  };
  std::unique_ptr<std::FILE, Close> m_file;
};

}  // namespace lightlab
