#include "decoded_video.hpp"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/imgutils.h>
#include <libavutil/pixdesc.h>
#include <libswscale/swscale.h>
}

#include <cmath>
#include <fstream>
#include <limits>

namespace lightlab::test {

namespace {

// The GIF muxer's loop count, from the NETSCAPE2.0 application extension.
int gifLoopCount(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::size_t at = bytes.find("NETSCAPE2.0");
  if (at == std::string::npos || at + 15 > bytes.size()) {
    return -2;
  }
  return static_cast<unsigned char>(bytes[at + 13]) | (static_cast<unsigned char>(bytes[at + 14]) << 8);
}

}  // namespace

DecodedVideo decodeVideo(const std::filesystem::path& path) {
  DecodedVideo out;
  av_log_set_level(AV_LOG_ERROR);
  AVFormatContext* format = nullptr;
  if (avformat_open_input(&format, path.c_str(), nullptr, nullptr) < 0) {
    out.error = "cannot open " + path.string();
    return out;
  }
  struct Closer {
    AVFormatContext** f;
    ~Closer() { avformat_close_input(f); }
  } closeFormat{&format};
  if (avformat_find_stream_info(format, nullptr) < 0) {
    out.error = "no stream info";
    return out;
  }
  const AVCodec* codec = nullptr;
  const int index = av_find_best_stream(format, AVMEDIA_TYPE_VIDEO, -1, -1, &codec, 0);
  if (index < 0 || !codec) {
    out.error = "no video stream";
    return out;
  }
  AVStream* stream = format->streams[index];
  out.container = format->iformat->name;
  out.codec = avcodec_get_name(stream->codecpar->codec_id);
  out.width = stream->codecpar->width;
  out.height = stream->codecpar->height;
  const char* pf = av_get_pix_fmt_name(static_cast<AVPixelFormat>(stream->codecpar->format));
  out.pixelFormat = pf ? pf : "";
  out.streamRate = av_q2d(av_guess_frame_rate(format, stream, nullptr));
  if (out.codec == "gif") {
    out.loop = gifLoopCount(path);
  }

  AVCodecContext* ctx = avcodec_alloc_context3(codec);
  struct CtxFree {
    AVCodecContext** c;
    ~CtxFree() { avcodec_free_context(c); }
  } freeCtx{&ctx};
  avcodec_parameters_to_context(ctx, stream->codecpar);
  if (avcodec_open2(ctx, codec, nullptr) < 0) {
    out.error = "cannot open decoder";
    return out;
  }
  AVPacket* packet = av_packet_alloc();
  AVFrame* frame = av_frame_alloc();
  SwsContext* sws = nullptr;
  std::vector<int64_t> pts;
  auto take = [&]() {
    while (avcodec_receive_frame(ctx, frame) == 0) {
      sws = sws_getCachedContext(sws, frame->width, frame->height, static_cast<AVPixelFormat>(frame->format),
                                 frame->width, frame->height, AV_PIX_FMT_RGBA,
                                 SWS_BICUBIC | SWS_ACCURATE_RND | SWS_FULL_CHR_H_INT, nullptr, nullptr, nullptr);
      // YUV back to RGB with the matrix the stream says (BT.709 from app/video).
      const int cs = frame->colorspace == AVCOL_SPC_BT709 ? SWS_CS_ITU709 : SWS_CS_DEFAULT;
      const int* coefficients = sws_getCoefficients(cs);
      sws_setColorspaceDetails(sws, coefficients, frame->color_range == AVCOL_RANGE_JPEG ? 1 : 0, coefficients, 1, 0,
                               1 << 16, 1 << 16);
      RgbaImage image;
      image.width = frame->width;
      image.height = frame->height;
      image.pixels.resize(4 * static_cast<std::size_t>(frame->width) * frame->height);
      uint8_t* dst[1] = {image.pixels.data()};
      const int dstStride[1] = {4 * frame->width};
      sws_scale(sws, frame->data, frame->linesize, 0, frame->height, dst, dstStride);
      out.frames.push_back(std::move(image));
      pts.push_back(frame->best_effort_timestamp);
      av_frame_unref(frame);
    }
  };
  while (av_read_frame(format, packet) >= 0) {
    if (packet->stream_index == index) {
      avcodec_send_packet(ctx, packet);
      take();
    }
    av_packet_unref(packet);
  }
  avcodec_send_packet(ctx, nullptr);
  take();
  sws_freeContext(sws);
  av_frame_free(&frame);
  av_packet_free(&packet);
  if (pts.size() >= 2 && pts.back() > pts.front()) {
    const double seconds = static_cast<double>(pts.back() - pts.front()) * av_q2d(stream->time_base);
    out.frameRate = static_cast<double>(pts.size() - 1) / seconds;
  }
  return out;
}

double psnr(const RgbaImage& a, const RgbaImage& b) {
  if (a.width != b.width || a.height != b.height || a.pixels.size() != b.pixels.size()) {
    return 0.0;
  }
  double sum = 0.0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < a.pixels.size(); i += 4) {
    for (std::size_t c = 0; c < 3; ++c) {
      const double d = static_cast<double>(a.pixels[i + c]) - static_cast<double>(b.pixels[i + c]);
      sum += d * d;
      ++n;
    }
  }
  if (sum == 0.0) {
    return std::numeric_limits<double>::infinity();
  }
  const double mse = sum / static_cast<double>(n);
  return 10.0 * std::log10(255.0 * 255.0 / mse);
}

}  // namespace lightlab::test
