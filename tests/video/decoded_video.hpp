#pragma once

// What a file written by app/video/ holds, read back with libavformat and
// libavcodec (not through app/video/, so the tests check the file, not the
// writer's idea of it).

#include "image/png_file.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace lightlab::test {

struct DecodedVideo {
  std::string error;        ///< empty when the file decoded
  std::string container;    ///< libavformat's name, e.g. "mov,mp4,m4a,3gp,3g2,mj2", "matroska,webm", "gif"
  std::string codec;        ///< "h264", "vp9", "gif"
  std::string pixelFormat;  ///< the stream's, e.g. "yuv420p", "bgra" (GIF decodes to BGRA)
  int width = 0;
  int height = 0;
  double frameRate = 0.0;         ///< from the frames' timestamps: (frames − 1) / (last pts − first pts)
  double streamRate = 0.0;        ///< av_guess_frame_rate of the stream
  int loop = -2;                  ///< GIF only: the NETSCAPE loop count (0 = forever); −2 when absent
  std::vector<RgbaImage> frames;  ///< every decoded frame as RGBA (BT.709 for YUV), in display order
};

DecodedVideo decodeVideo(const std::filesystem::path& path);

/// Peak signal-to-noise ratio over R, G and B in dB (infinity when equal).
double psnr(const RgbaImage& a, const RgbaImage& b);

}  // namespace lightlab::test
