#pragma once

#include "image/png_file.hpp"
#include "video/animation_format.hpp"

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

namespace lightlab {

/// What an animation is opened with.
struct AnimationSettings {
  std::filesystem::path output;  ///< a .mp4/.webm/.gif file, or the folder for PNG frames
  AnimationFormat format = AnimationFormat::Mp4;
  int width = 0;  ///< every frame's size; even for Mp4 (needsEvenSize)
  int height = 0;
  int fps = 30;  ///< frames per second, 1 to kMaxAnimationFps
  /// Names the PNG frames "<stem>-0000.png", "<stem>-0001.png", ... (PngFolder only).
  std::string frameStem = "frame";
};

inline constexpr int kMaxAnimationFps = 120;

/// Writes an animation one RGBA frame at a time, as `lightlab render
/// --animate` and the viewer's File ▸ Export animation… both do:
///
///     std::string error;
///     auto writer = openAnimationWriter(settings, &error);   // nullptr: error names the file
///     for (each frame) if (auto e = writer->addFrame(image, sceneJson)) { report *e; return; }
///     if (auto e = writer->finish()) report *e;               // or writer->cancel()
///
/// Nothing appears under `settings.output` before finish() succeeds: the
/// file is written to a hidden temporary beside it (io/atomic_file) and
/// renamed at the end; PNG frames go to a hidden folder inside the output
/// folder and are moved out at the end. cancel(), a failure, or destroying
/// the writer without finish() removes everything it wrote.
///
/// Threading: no global state; one writer may be used from one thread at a
/// time (any thread; it needs no GL context: frames arrive as pixels).
/// addFrame encodes at once (MP4, WebM: one frame's colour conversion and
/// encoding; PNG: one file) except for GIF, whose palette needs every frame
/// first: there addFrame only counts colours and keeps the frame, and
/// finish() dithers and encodes them all (see gif_writer.cpp), so a caller
/// that must stay responsive should run finish() off its UI thread or
/// accept one long call.
class AnimationWriter {
 public:
  virtual ~AnimationWriter() = default;
  AnimationWriter() = default;
  AnimationWriter(const AnimationWriter&) = delete;
  AnimationWriter& operator=(const AnimationWriter&) = delete;

  /// Appends the next frame: `frame` must be width×height RGBA8, top row
  /// first (as renderOffscreen gives); `sceneJson` is the scene it shows
  /// (kept in each PNG frame's lightlab:scene chunk; the video formats
  /// ignore it). Returns nullopt or a message naming the file; after an
  /// error the writer has cancelled itself and takes no more frames.
  virtual std::optional<std::string> addFrame(const RgbaImage& frame, std::string_view sceneJson) = 0;

  /// Flushes the encoder and moves the result into place. Returns nullopt,
  /// or a message naming the file (and then nothing is left behind).
  /// An animation needs at least one frame.
  virtual std::optional<std::string> finish() = 0;

  /// Stops and removes whatever was written. Safe to call at any time and
  /// more than once; finish() after cancel() is an error.
  virtual void cancel() = 0;

  /// Frames added so far.
  virtual int frameCount() const = 0;
};

/// Checks the settings (size, fps, the output's folder, the encoder being
/// in this FFmpeg) and opens the writer, or returns nullptr with `*error`
/// naming the file and what was wrong, e.g.
///   "out/a.mp4: H.264 (yuv420p) needs an even width and height, not 161x96: use 160x96 or 162x96"
///   "missing/a.gif: cannot write: folder 'missing' does not exist"
std::unique_ptr<AnimationWriter> openAnimationWriter(const AnimationSettings& settings, std::string* error);

}  // namespace lightlab
