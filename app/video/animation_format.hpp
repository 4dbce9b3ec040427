#pragma once

#include <filesystem>
#include <optional>
#include <string_view>

namespace lightlab {

/// What an animation is written as; the output's name chooses it.
enum class AnimationFormat {
  Mp4,        ///< H.264 (libx264), yuv420p: plays in PowerPoint, Keynote, Google Slides and browsers
  WebM,       ///< VP9 (libvpx-vp9), yuv420p
  Gif,        ///< one palette for the whole animation, dithered, looping forever
  PngFolder,  ///< numbered PNGs in a folder, each carrying its frame's scene
};

/// .mp4, .webm or .gif (case-insensitive) by extension; a folder (one that
/// exists, or a name ending in '/') is PngFolder; anything else nullopt.
std::optional<AnimationFormat> animationFormatFor(const std::filesystem::path& output);

/// "MP4 (H.264)", "WebM (VP9)", "GIF", "PNG frames": for messages and menus.
std::string_view animationFormatName(AnimationFormat format);

/// H.264 in yuv420p halves the chroma resolution in both directions, so
/// libx264 refuses odd sizes; the others take any size.
bool needsEvenSize(AnimationFormat format);

}  // namespace lightlab
