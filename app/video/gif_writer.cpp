#include "video/gif_writer.hpp"

#include "io/atomic_file.hpp"
#include "video/av_support.hpp"

extern "C" {
#include <libavfilter/buffersink.h>
#include <libavfilter/buffersrc.h>
}

#include <cstring>
#include <vector>

namespace lightlab {

// Why two passes over kept frames: palettegen emits its palette only at the
// end of its input, and paletteuse needs that palette before it can map the
// first frame, so no frame can be encoded before the last has been seen.
// One filter graph with `split` would keep the frames just the same (queued
// on the link into paletteuse), but out of sight; here the writer keeps a
// reference to each RGBA frame itself, feeds palettegen as each arrives (so
// counting colours is spread over addFrame calls), and at finish() builds
// the second graph (frames + palette → paletteuse → PAL8) and encodes. The
// cost is memory: width × height × 4 bytes a frame until finish() (a
// 160×96 test clip: 60 kB a frame; 1920×1080: 8 MB a frame). GIFs for
// slides are short and small; long or large animations belong in MP4.

namespace {

// A buffer source for RGBA (or `format`) frames with time base 1/fps.
AVFilterContext* bufferSource(AVFilterGraph* graph, const char* name, int width, int height, AVPixelFormat format,
                              int fps) {
  const std::string args = "video_size=" + std::to_string(width) + "x" + std::to_string(height) +
                           ":pix_fmt=" + std::to_string(static_cast<int>(format)) + ":time_base=1/" +
                           std::to_string(fps) + ":pixel_aspect=1/1";
  AVFilterContext* ctx = nullptr;
  if (avfilter_graph_create_filter(&ctx, avfilter_get_by_name("buffer"), name, args.c_str(), nullptr, graph) < 0) {
    return nullptr;
  }
  return ctx;
}

AVFilterContext* filter(AVFilterGraph* graph, const char* type, const char* name, const char* args) {
  AVFilterContext* ctx = nullptr;
  const AVFilter* f = avfilter_get_by_name(type);
  if (!f || avfilter_graph_create_filter(&ctx, f, name, args, nullptr, graph) < 0) {
    return nullptr;
  }
  return ctx;
}

class GifWriter final : public AnimationWriter {
 public:
  GifWriter(AtomicFile file, const AnimationSettings& settings) : m_file(std::move(file)), m_settings(settings) {}
  ~GifWriter() override { cancel(); }

  bool openPaletteGraph(std::string* error) {
    m_paletteGraph.reset(avfilter_graph_alloc());
    AVFilterGraph* g = m_paletteGraph.get();
    m_paletteIn =
        g ? bufferSource(g, "in", m_settings.width, m_settings.height, AV_PIX_FMT_RGBA, m_settings.fps) : nullptr;
    // stats_mode=full: the colours of all frames count alike; no colour is
    // kept back for transparency (every pixel is opaque).
    AVFilterContext* gen =
        g ? filter(g, "palettegen", "palettegen", "max_colors=256:reserve_transparent=0:stats_mode=full") : nullptr;
    m_paletteOut = g ? filter(g, "buffersink", "out", nullptr) : nullptr;
    if (!m_paletteIn || !gen || !m_paletteOut || avfilter_link(m_paletteIn, 0, gen, 0) < 0 ||
        avfilter_link(gen, 0, m_paletteOut, 0) < 0 || avfilter_graph_config(g, nullptr) < 0) {
      *error = "cannot set up palettegen";
      return false;
    }
    return true;
  }

  std::optional<std::string> addFrame(const RgbaImage& image, std::string_view) override {
    if (!m_paletteGraph) {
      return name() + ": cannot add a frame: the export was cancelled or finished";
    }
    if (image.width != m_settings.width || image.height != m_settings.height) {
      const std::string problem = name() + ": frame " + std::to_string(m_frames.size()) + " is " +
                                  std::to_string(image.width) + "x" + std::to_string(image.height) + ", not " +
                                  std::to_string(m_settings.width) + "x" + std::to_string(m_settings.height);
      cancel();
      return problem;
    }
    av::FramePtr frame = av::allocFrame(AV_PIX_FMT_RGBA, image.width, image.height);
    if (!frame) {
      cancel();
      return name() + ": out of memory";
    }
    const std::size_t row = 4 * static_cast<std::size_t>(image.width);
    for (int y = 0; y < image.height; ++y) {
      std::memcpy(frame->data[0] + static_cast<std::ptrdiff_t>(y) * frame->linesize[0], image.pixels.data() + y * row,
                  row);
    }
    frame->pts = static_cast<int64_t>(m_frames.size());
    // KEEP_REF: the graph takes a reference of its own; PUSH: palettegen
    // counts this frame's colours now rather than all at finish().
    const int rc =
        av_buffersrc_add_frame_flags(m_paletteIn, frame.get(), AV_BUFFERSRC_FLAG_KEEP_REF | AV_BUFFERSRC_FLAG_PUSH);
    if (rc < 0) {
      cancel();
      return name() + ": palettegen: " + av::errorText(rc);
    }
    m_frames.push_back(std::move(frame));
    return std::nullopt;
  }

  std::optional<std::string> finish() override {
    if (!m_paletteGraph) {
      return name() + ": cannot finish: the export was cancelled or finished";
    }
    if (m_frames.empty()) {
      cancel();
      return name() + ": an animation needs at least one frame";
    }
    std::string error;
    if (!encodeAll(&error)) {
      cancel();
      return name() + ": " + error;
    }
    m_paletteGraph.reset();
    m_frames.clear();
    return m_file.commit();
  }

  void cancel() override {
    m_paletteGraph.reset();
    m_frames.clear();
    m_file.abandon();
  }

  int frameCount() const override { return static_cast<int>(m_frames.size()); }

 private:
  std::string name() const { return m_file.path().string(); }

  bool encodeAll(std::string* error) {
    // Pass 1's end: the palette, a 16×16 frame of its 256 colours.
    int rc = av_buffersrc_add_frame_flags(m_paletteIn, nullptr, 0);
    av::FramePtr palette(av_frame_alloc());
    if (rc < 0 || !palette || (rc = av_buffersink_get_frame(m_paletteOut, palette.get())) < 0) {
      *error = "palettegen: " + av::errorText(rc);
      return false;
    }

    // Pass 2: every kept frame through paletteuse with that one palette.
    av::FilterGraphPtr graph(avfilter_graph_alloc());
    AVFilterGraph* g = graph.get();
    AVFilterContext* in =
        g ? bufferSource(g, "in", m_settings.width, m_settings.height, AV_PIX_FMT_RGBA, m_settings.fps) : nullptr;
    AVFilterContext* pal = g ? bufferSource(g, "palette", palette->width, palette->height,
                                            static_cast<AVPixelFormat>(palette->format), m_settings.fps)
                             : nullptr;
    AVFilterContext* use = g ? filter(g, "paletteuse", "paletteuse", "dither=sierra2_4a") : nullptr;
    AVFilterContext* out = g ? filter(g, "buffersink", "out", nullptr) : nullptr;
    if (!in || !pal || !use || !out || avfilter_link(in, 0, use, 0) < 0 || avfilter_link(pal, 0, use, 1) < 0 ||
        avfilter_link(use, 0, out, 0) < 0 || avfilter_graph_config(g, nullptr) < 0) {
      *error = "cannot set up paletteuse";
      return false;
    }
    // The palette once, then the end of that input: paletteuse keeps using
    // the last palette it had for every later frame.
    palette->pts = 0;
    if ((rc = av_buffersrc_add_frame_flags(pal, palette.get(), 0)) < 0 ||
        (rc = av_buffersrc_add_frame_flags(pal, nullptr, 0)) < 0) {
      *error = "paletteuse: " + av::errorText(rc);
      return false;
    }

    AVDictionary* muxerOptions = nullptr;
    av_dict_set(&muxerOptions, "loop", "0", 0);  // 0: loop forever
    std::string reason;
    auto stream =
        av::EncodedStream::open(m_file.temporaryPath().string(), "gif", "gif", m_settings.width, m_settings.height,
                                m_settings.fps, AV_PIX_FMT_PAL8, nullptr, &muxerOptions, &reason);
    av_dict_free(&muxerOptions);
    if (!stream) {
      *error = reason;
      return false;
    }
    av::FramePtr mapped(av_frame_alloc());
    auto drain = [&]() -> bool {
      for (;;) {
        const int r = av_buffersink_get_frame(out, mapped.get());
        if (r == AVERROR(EAGAIN) || r == AVERROR_EOF) {
          return true;
        }
        if (r < 0) {
          *error = "paletteuse: " + av::errorText(r);
          return false;
        }
        const bool ok = stream->encode(mapped.get(), error);
        av_frame_unref(mapped.get());
        if (!ok) {
          return false;
        }
      }
    };
    for (av::FramePtr& frame : m_frames) {
      if ((rc = av_buffersrc_add_frame_flags(in, frame.get(), 0)) < 0) {
        *error = "paletteuse: " + av::errorText(rc);
        return false;
      }
      frame.reset();  // the graph holds it now; let it go once mapped
      if (!drain()) {
        return false;
      }
    }
    if ((rc = av_buffersrc_add_frame_flags(in, nullptr, 0)) < 0) {
      *error = "paletteuse: " + av::errorText(rc);
      return false;
    }
    return drain() && stream->finish(error);
  }

  AtomicFile m_file;
  AnimationSettings m_settings;
  av::FilterGraphPtr m_paletteGraph;
  AVFilterContext* m_paletteIn = nullptr;
  AVFilterContext* m_paletteOut = nullptr;
  std::vector<av::FramePtr> m_frames;
};

}  // namespace

std::unique_ptr<AnimationWriter> openGifWriter(const AnimationSettings& settings, std::string* error) {
  std::optional<AtomicFile> file = AtomicFile::create(settings.output, error);
  if (!file) {
    return nullptr;
  }
  if (!avcodec_find_encoder(AV_CODEC_ID_GIF) || !avfilter_get_by_name("palettegen") ||
      !avfilter_get_by_name("paletteuse")) {
    *error = settings.output.string() + ": this FFmpeg lacks the GIF encoder or palettegen/paletteuse";
    return nullptr;
  }
  auto writer = std::make_unique<GifWriter>(std::move(*file), settings);
  std::string reason;
  if (!writer->openPaletteGraph(&reason)) {
    *error = settings.output.string() + ": " + reason;
    return nullptr;
  }
  return writer;
}

}  // namespace lightlab
