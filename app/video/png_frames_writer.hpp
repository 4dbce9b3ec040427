#pragma once

#include "video/animation_writer.hpp"

namespace lightlab {

/// Numbered PNGs "<frameStem>-0000.png", ... in an existing folder, each
/// written by image/png_file with its frame's scene in the lightlab:scene
/// chunk, byte for byte what `lightlab render` writes for that scene. They
/// are written into a hidden folder inside the output folder and moved out
/// by finish(), so a cancelled or failed export leaves the folder as it was.
std::unique_ptr<AnimationWriter> openPngFramesWriter(const AnimationSettings& settings, std::string* error);

}  // namespace lightlab
