#pragma once

#include "video/animation_writer.hpp"

namespace lightlab {

/// A looping GIF with one 256-colour palette for the whole animation
/// (libavfilter's palettegen over every frame), each frame dithered to it
/// (paletteuse, Sierra-2-4A error diffusion). See gif_writer.cpp for why the
/// frames are kept until finish().
std::unique_ptr<AnimationWriter> openGifWriter(const AnimationSettings& settings, std::string* error);

}  // namespace lightlab
