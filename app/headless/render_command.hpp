#pragma once

#include <optional>
#include <string>
#include <vector>

namespace lightlab {

/// `lightlab render` as parsed from the command line.
struct RenderCommand {
  std::vector<std::string> inputs;  ///< scene files or LightLab PNGs
  std::string output;               ///< a .png file, or a folder (existing, or ending in '/')
  int width = 1280;
  int height = 720;
  std::vector<std::string> sets;  ///< "key.path=value"
  std::string sweep;              ///< "key.path=v1,v2,..." (empty: none)
  bool lightMarkers = false;
  bool labels = false;  ///< each object's exponent under it, as the viewer's sweep labels
  bool verbose = false;
  /// --lang: the language of a lesson's handout (its page, its steps' texts,
  /// the labels' words): a shipped catalog's code ("es", "de", "zh_CN",
  /// also "es_ES" or "zh"), "pseudo", or "en"; empty is English. The
  /// environment's locale is not read: a handout's language is the command's.
  std::string language;

  /// Animation (issue 12): any of these makes OUT an animation, its
  /// extension choosing the format (.mp4, .webm, .gif, or a folder of PNGs).
  std::vector<std::string> animate;  ///< "key.path=FROM..TO[:log]", run together
  std::vector<std::string> orbit;    ///< "light:K" or "camera"
  std::optional<int> frames;         ///< default kDefaultAnimationFrames
  std::optional<int> fps;            ///< default kDefaultAnimationFps
};

inline constexpr int kDefaultAnimationFrames = 60;
inline constexpr int kDefaultAnimationFps = 30;
inline constexpr int kMaxAnimationFrames = 10000;

inline constexpr int kMaxRenderSize = 16384;

/// Renders every input (and every sweep value) through one EGL context; with
/// --animate or --orbit, the frames of one animation (exit 1 and nothing
/// written when any frame's scene is invalid, the output cannot be written,
/// or the encoder fails).
/// Prints one line per written file on stdout and one clear message per
/// failure on stderr. Returns 0 when everything was written, 1 otherwise.
int runRenderCommand(const RenderCommand& command);

/// Splits "a,b,[1,2,3]" at commas outside brackets and quotes.
std::vector<std::string> splitSweepValues(const std::string& list);

}  // namespace lightlab
