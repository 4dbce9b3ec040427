#pragma once

#include "video/animation_writer.hpp"

namespace lightlab {

/// MP4 (libx264, yuv420p, CRF 16) or WebM (libvpx-vp9, yuv420p, CRF 24):
/// each frame converted from RGBA (BT.709, limited range, tagged so) and
/// encoded as it arrives. The settings are checked by openAnimationWriter.
std::unique_ptr<AnimationWriter> openVideoWriter(const AnimationSettings& settings, std::string* error);

}  // namespace lightlab
