#include "video/video_writer.hpp"

#include "io/atomic_file.hpp"
#include "video/av_support.hpp"

extern "C" {
#include <libavutil/opt.h>
}

namespace lightlab {

namespace {

class VideoWriter final : public AnimationWriter {
 public:
  VideoWriter(AtomicFile file, std::unique_ptr<av::EncodedStream> stream, av::SwsPtr sws, av::FramePtr frame)
      : m_file(std::move(file)), m_stream(std::move(stream)), m_sws(std::move(sws)), m_frame(std::move(frame)) {}
  ~VideoWriter() override { cancel(); }

  std::optional<std::string> addFrame(const RgbaImage& image, std::string_view) override {
    if (!m_stream) {
      return name() + ": cannot add a frame: the export was cancelled or finished";
    }
    if (image.width != m_frame->width || image.height != m_frame->height) {
      const std::string problem = name() + ": frame " + std::to_string(m_count) + " is " + std::to_string(image.width) +
                                  "x" + std::to_string(image.height) + ", not " + std::to_string(m_frame->width) + "x" +
                                  std::to_string(m_frame->height);
      cancel();
      return problem;
    }
    std::string error;
    // The encoder may still hold the previous frame's buffers (lookahead).
    if (av_frame_make_writable(m_frame.get()) < 0) {
      cancel();
      return name() + ": out of memory";
    }
    const uint8_t* src[1] = {image.pixels.data()};
    const int srcStride[1] = {4 * image.width};
    sws_scale(m_sws.get(), src, srcStride, 0, image.height, m_frame->data, m_frame->linesize);
    m_frame->pts = m_count;
    if (!m_stream->encode(m_frame.get(), &error)) {
      cancel();
      return name() + ": " + error;
    }
    ++m_count;
    return std::nullopt;
  }

  std::optional<std::string> finish() override {
    if (!m_stream) {
      return name() + ": cannot finish: the export was cancelled or finished";
    }
    if (m_count == 0) {
      cancel();
      return name() + ": an animation needs at least one frame";
    }
    std::string error;
    if (!m_stream->finish(&error)) {
      cancel();
      return name() + ": " + error;
    }
    m_stream.reset();
    return m_file.commit();
  }

  void cancel() override {
    m_stream.reset();  // closes the temporary before it is removed
    m_file.abandon();
  }

  int frameCount() const override { return m_count; }

 private:
  std::string name() const { return m_file.path().string(); }

  AtomicFile m_file;
  std::unique_ptr<av::EncodedStream> m_stream;
  av::SwsPtr m_sws;
  av::FramePtr m_frame;
  int m_count = 0;
};

}  // namespace

std::unique_ptr<AnimationWriter> openVideoWriter(const AnimationSettings& settings, std::string* error) {
  std::optional<AtomicFile> file = AtomicFile::create(settings.output, error);
  if (!file) {
    return nullptr;
  }
  const bool mp4 = settings.format == AnimationFormat::Mp4;
  AVDictionary* codecOptions = nullptr;
  AVDictionary* muxerOptions = nullptr;
  if (mp4) {
    // CRF 16: visually lossless; at 160x96 the frames come back within
    // about 1 dB of what yuv420p itself allows (42 dB against the RGB still:
    // the halved chroma blurs coloured edges, and small frames are mostly
    // edge). "medium" is x264's default trade of speed for size. yuv420p
    // gives the High profile every player takes.
    av_dict_set(&codecOptions, "crf", "16", 0);
    av_dict_set(&codecOptions, "preset", "medium", 0);
    // The index at the front, so a browser or a slide plays before the whole file arrives.
    av_dict_set(&muxerOptions, "movflags", "+faststart", 0);
  } else {
    // Constant quality (b:v 0 with a CRF); "good" with cpu-used 4 and row
    // threading is libvpx's usual speed for files rather than live streams.
    av_dict_set(&codecOptions, "crf", "24", 0);
    av_dict_set(&codecOptions, "b", "0", 0);
    av_dict_set(&codecOptions, "deadline", "good", 0);
    av_dict_set(&codecOptions, "cpu-used", "4", 0);
    av_dict_set(&codecOptions, "row-mt", "1", 0);
  }
  std::string reason;
  auto stream = av::EncodedStream::open(file->temporaryPath().string(), mp4 ? "mp4" : "webm",
                                        mp4 ? "libx264" : "libvpx-vp9", settings.width, settings.height, settings.fps,
                                        AV_PIX_FMT_YUV420P, &codecOptions, &muxerOptions, &reason);
  av_dict_free(&codecOptions);
  av_dict_free(&muxerOptions);
  if (!stream) {
    *error = settings.output.string() + ": " + reason;
    return nullptr;
  }
  // Full-range sRGB in, BT.709 limited range out (the tags EncodedStream
  // writes); chroma taken from every input pixel before it is halved
  // (FULL_CHR_H_INP) and rounded accurately: without these, sharp
  // coloured edges lose about 3 dB.
  av::SwsPtr sws(sws_getContext(
      settings.width, settings.height, AV_PIX_FMT_RGBA, settings.width, settings.height, AV_PIX_FMT_YUV420P,
      SWS_BICUBIC | SWS_ACCURATE_RND | SWS_FULL_CHR_H_INT | SWS_FULL_CHR_H_INP, nullptr, nullptr, nullptr));
  av::FramePtr frame = av::allocFrame(AV_PIX_FMT_YUV420P, settings.width, settings.height);
  if (!sws || !frame) {
    *error = settings.output.string() + ": cannot set up the colour conversion";
    return nullptr;
  }
  const int* bt709 = sws_getCoefficients(SWS_CS_ITU709);
  sws_setColorspaceDetails(sws.get(), bt709, 1, bt709, 0, 0, 1 << 16, 1 << 16);
  return std::make_unique<VideoWriter>(std::move(*file), std::move(stream), std::move(sws), std::move(frame));
}

}  // namespace lightlab
