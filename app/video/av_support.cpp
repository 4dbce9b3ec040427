#include "video/av_support.hpp"

extern "C" {
#include <libavutil/error.h>
#include <libavutil/log.h>
#include <libavutil/opt.h>
}

namespace lightlab::av {

void OutputFormatFree::operator()(AVFormatContext* f) const {
  if (f && f->pb && !(f->oformat->flags & AVFMT_NOFILE)) {
    avio_closep(&f->pb);
  }
  avformat_free_context(f);
}

void quietLogs() {
  av_log_set_level(AV_LOG_ERROR);
}

std::string errorText(int code) {
  char text[AV_ERROR_MAX_STRING_SIZE] = {};
  av_strerror(code, text, sizeof text);
  return text;
}

FramePtr allocFrame(AVPixelFormat format, int width, int height) {
  FramePtr frame(av_frame_alloc());
  if (!frame) {
    return nullptr;
  }
  frame->format = format;
  frame->width = width;
  frame->height = height;
  if (av_frame_get_buffer(frame.get(), 0) < 0) {
    return nullptr;
  }
  return frame;
}

std::unique_ptr<EncodedStream> EncodedStream::open(const std::string& path, const char* muxer, const char* codecName,
                                                   int width, int height, int fps, AVPixelFormat pixelFormat,
                                                   AVDictionary** codecOptions, AVDictionary** muxerOptions,
                                                   std::string* error) {
  std::unique_ptr<EncodedStream> s(new EncodedStream());
  const AVCodec* codec = avcodec_find_encoder_by_name(codecName);
  if (!codec) {
    *error = std::string("this FFmpeg has no ") + codecName + " encoder";
    return nullptr;
  }
  AVFormatContext* format = nullptr;
  int rc = avformat_alloc_output_context2(&format, nullptr, muxer, path.c_str());
  if (rc < 0 || !format) {
    *error = std::string("no ") + muxer + " muxer: " + errorText(rc);
    return nullptr;
  }
  s->m_format.reset(format);
  s->m_codec.reset(avcodec_alloc_context3(codec));
  s->m_packet.reset(av_packet_alloc());
  s->m_stream = avformat_new_stream(format, nullptr);
  if (!s->m_codec || !s->m_packet || !s->m_stream) {
    *error = "out of memory";
    return nullptr;
  }
  AVCodecContext* c = s->m_codec.get();
  c->width = width;
  c->height = height;
  c->pix_fmt = pixelFormat;
  c->time_base = AVRational{1, fps};
  c->framerate = AVRational{fps, 1};
  c->sample_aspect_ratio = AVRational{1, 1};
  if (format->oformat->flags & AVFMT_GLOBALHEADER) {
    c->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
  }
  if (pixelFormat == AV_PIX_FMT_YUV420P) {
    // What the RGB→YUV conversion uses (video_writer.cpp), said in the
    // stream so players convert back with the same matrix.
    c->colorspace = AVCOL_SPC_BT709;
    c->color_primaries = AVCOL_PRI_BT709;
    c->color_trc = AVCOL_TRC_BT709;
    c->color_range = AVCOL_RANGE_MPEG;
  }
  if ((rc = avcodec_open2(c, codec, codecOptions)) < 0) {
    *error = std::string(codecName) + ": " + errorText(rc);
    return nullptr;
  }
  if ((rc = avcodec_parameters_from_context(s->m_stream->codecpar, c)) < 0) {
    *error = errorText(rc);
    return nullptr;
  }
  s->m_stream->time_base = c->time_base;
  s->m_stream->avg_frame_rate = c->framerate;
  if ((rc = avio_open(&format->pb, path.c_str(), AVIO_FLAG_WRITE)) < 0) {
    *error = errorText(rc);
    return nullptr;
  }
  if ((rc = avformat_write_header(format, muxerOptions)) < 0) {
    *error = errorText(rc);
    return nullptr;
  }
  return s;
}

bool EncodedStream::encode(const AVFrame* frame, std::string* error) {
  int rc = avcodec_send_frame(m_codec.get(), frame);
  if (rc < 0) {
    *error = "encoding: " + errorText(rc);
    return false;
  }
  for (;;) {
    rc = avcodec_receive_packet(m_codec.get(), m_packet.get());
    if (rc == AVERROR(EAGAIN) || rc == AVERROR_EOF) {
      return true;
    }
    if (rc < 0) {
      *error = "encoding: " + errorText(rc);
      return false;
    }
    if (m_packet->duration == 0) {
      m_packet->duration = 1;  // one frame, in the codec's time base of 1/fps
    }
    av_packet_rescale_ts(m_packet.get(), m_codec->time_base, m_stream->time_base);
    m_packet->stream_index = m_stream->index;
    rc = av_interleaved_write_frame(m_format.get(), m_packet.get());  // takes the packet's reference
    if (rc < 0) {
      *error = "writing: " + errorText(rc);
      return false;
    }
  }
}

bool EncodedStream::finish(std::string* error) {
  if (!encode(nullptr, error)) {
    return false;
  }
  int rc = av_write_trailer(m_format.get());
  if (rc < 0) {
    *error = "writing: " + errorText(rc);
    return false;
  }
  rc = avio_closep(&m_format->pb);
  if (rc < 0) {
    *error = "writing: " + errorText(rc);
    return false;
  }
  return true;
}

}  // namespace lightlab::av
