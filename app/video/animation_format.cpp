#include "video/animation_format.hpp"

#include <algorithm>
#include <cctype>
#include <string>

namespace lightlab {

std::optional<AnimationFormat> animationFormatFor(const std::filesystem::path& output) {
  std::error_code ec;
  const std::string text = output.string();
  if (text.ends_with('/') || std::filesystem::is_directory(output, ec)) {
    return AnimationFormat::PngFolder;
  }
  std::string ext = output.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (ext == ".mp4") {
    return AnimationFormat::Mp4;
  }
  if (ext == ".webm") {
    return AnimationFormat::WebM;
  }
  if (ext == ".gif") {
    return AnimationFormat::Gif;
  }
  return std::nullopt;
}

std::string_view animationFormatName(AnimationFormat format) {
  switch (format) {
    case AnimationFormat::Mp4: return "MP4 (H.264)";
    case AnimationFormat::WebM: return "WebM (VP9)";
    case AnimationFormat::Gif: return "GIF";
    case AnimationFormat::PngFolder: return "PNG frames";
  }
  return "?";
}

bool needsEvenSize(AnimationFormat format) {
  return format == AnimationFormat::Mp4;
}

}  // namespace lightlab
