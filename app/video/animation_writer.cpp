#include "video/animation_writer.hpp"

#include "video/av_support.hpp"
#include "video/gif_writer.hpp"
#include "video/png_frames_writer.hpp"
#include "video/video_writer.hpp"

#include <algorithm>

namespace lightlab {

std::unique_ptr<AnimationWriter> openAnimationWriter(const AnimationSettings& s, std::string* error) {
  const std::string name = s.output.string();
  if (s.width < 1 || s.height < 1) {
    *error =
        name + ": width and height must be at least 1, not " + std::to_string(s.width) + "x" + std::to_string(s.height);
    return nullptr;
  }
  if (s.fps < 1 || s.fps > kMaxAnimationFps) {
    *error = name + ": frames per second must be 1 to " + std::to_string(kMaxAnimationFps) + ", not " +
             std::to_string(s.fps);
    return nullptr;
  }
  if (needsEvenSize(s.format) && (s.width % 2 != 0 || s.height % 2 != 0)) {
    const int w0 = s.width - s.width % 2, h0 = s.height - s.height % 2;
    const int w1 = s.width + s.width % 2, h1 = s.height + s.height % 2;
    *error = name + ": H.264 (yuv420p) needs an even width and height, not " + std::to_string(s.width) + "x" +
             std::to_string(s.height) + ": use " + std::to_string(std::max(w0, 2)) + "x" +
             std::to_string(std::max(h0, 2)) + " or " + std::to_string(w1) + "x" + std::to_string(h1);
    return nullptr;
  }
  av::quietLogs();
  switch (s.format) {
    case AnimationFormat::Mp4:
    case AnimationFormat::WebM: return openVideoWriter(s, error);
    case AnimationFormat::Gif: return openGifWriter(s, error);
    case AnimationFormat::PngFolder: return openPngFramesWriter(s, error);
  }
  *error = name + ": unknown animation format";
  return nullptr;
}

}  // namespace lightlab
