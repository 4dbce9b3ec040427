#pragma once

// Ownership and error text for the FFmpeg objects app/video/ uses. Only
// video/'s sources include this (and so libav*); the layer's public headers
// do not.

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavfilter/avfilter.h>
#include <libavformat/avformat.h>
#include <libavutil/frame.h>
#include <libswscale/swscale.h>
}

#include <memory>
#include <string>

namespace lightlab::av {

struct CodecContextFree {
  void operator()(AVCodecContext* c) const { avcodec_free_context(&c); }
};
struct FrameFree {
  void operator()(AVFrame* f) const { av_frame_free(&f); }
};
struct PacketFree {
  void operator()(AVPacket* p) const { av_packet_free(&p); }
};
struct FilterGraphFree {
  void operator()(AVFilterGraph* g) const { avfilter_graph_free(&g); }
};
struct SwsFree {
  void operator()(SwsContext* s) const { sws_freeContext(s); }
};
/// An output AVFormatContext, its AVIOContext closed first when open.
struct OutputFormatFree {
  void operator()(AVFormatContext* f) const;
};

using CodecContextPtr = std::unique_ptr<AVCodecContext, CodecContextFree>;
using FramePtr = std::unique_ptr<AVFrame, FrameFree>;
using PacketPtr = std::unique_ptr<AVPacket, PacketFree>;
using FilterGraphPtr = std::unique_ptr<AVFilterGraph, FilterGraphFree>;
using SwsPtr = std::unique_ptr<SwsContext, SwsFree>;
using OutputFormatPtr = std::unique_ptr<AVFormatContext, OutputFormatFree>;

/// FFmpeg logs to stderr from a process-wide level; LightLab reports its
/// own errors, so only FFmpeg's errors are let through (AV_LOG_ERROR), and
/// libx264's and palettegen's statistics stay out of the user's terminal.
void quietLogs();

/// av_strerror's text for an AVERROR code ("Invalid argument").
std::string errorText(int code);

/// A new width×height frame of `format` with its buffers allocated, or null.
FramePtr allocFrame(AVPixelFormat format, int width, int height);

/// An encoded stream in a container written to `path` (any name: `muxer`
/// names the container, as the temporary file has no telling extension).
/// Owns the muxer and the encoder; used by the video and GIF writers.
class EncodedStream {
 public:
  /// Opens the encoder (`codecName`, e.g. "libx264", or "gif") with `setup`
  /// having set its options, and the muxer on `path`, writing the header
  /// with `muxerOptions` ("movflags=+faststart" style, key=value:...).
  /// Returns nullptr with `*error` (the reason only).
  static std::unique_ptr<EncodedStream> open(const std::string& path, const char* muxer, const char* codecName,
                                             int width, int height, int fps, AVPixelFormat pixelFormat,
                                             AVDictionary** codecOptions, AVDictionary** muxerOptions,
                                             std::string* error);
  /// Encodes `frame` (nullptr flushes) and writes every packet it gives.
  /// Returns false with `*error` (the reason) on failure.
  bool encode(const AVFrame* frame, std::string* error);
  /// Flushes the encoder, writes the trailer and closes the file.
  bool finish(std::string* error);
  AVCodecContext* codec() const { return m_codec.get(); }

 private:
  EncodedStream() = default;
  OutputFormatPtr m_format;
  CodecContextPtr m_codec;
  PacketPtr m_packet;
  AVStream* m_stream = nullptr;
};

}  // namespace lightlab::av
