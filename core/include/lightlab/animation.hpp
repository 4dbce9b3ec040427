#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace lightlab {

/// How an animated parameter steps from its first value to its last.
enum class AnimationSteps {
  Linear,       ///< equal differences: FROM + (TO − FROM)·t
  Logarithmic,  ///< equal ratios: FROM·(TO/FROM)^t, for α (FROM, TO > 0)
};

/// One `--animate 'KEY=FROM..TO[:log]'`: a scene key path (any `--set` path)
/// and the number it takes in the first and the last frame.
struct AnimatedParameter {
  std::string keyPath;  ///< e.g. objects[0].material.shininess
  double from = 0.0;
  double to = 0.0;
  AnimationSteps steps = AnimationSteps::Linear;
  friend bool operator==(const AnimatedParameter&, const AnimatedParameter&) = default;
};

/// Why an animate spec was refused. `keyPath` is empty when the text has no
/// key (no '='); the message says what was expected, e.g.
///   "expected KEY=FROM..TO or KEY=FROM..TO:log, e.g. objects[0].material.shininess=1..1000:log"
///   ":log needs FROM and TO greater than 0 (got 0..1000)"
struct AnimateSpecError {
  std::string keyPath;
  std::string message;
  /// True when the text is well formed but its values cannot be (":log"
  /// with FROM or TO ≤ 0): a bad value, where false is bad usage.
  bool badValue = false;
};

/// Parses "objects[0].material.shininess=1..1000:log". FROM and TO are
/// finite numbers (JSON or C syntax: 1, -2.5, 1e3); ":log" needs both > 0.
/// Whether the key exists and the values are within the parameter's limits
/// is not checked here: each frame's values go through the scene validator
/// (parseScene with overrides), which reads core/parameters and names the
/// key path.
std::variant<AnimatedParameter, AnimateSpecError> parseAnimateSpec(std::string_view text);

/// The value of `p` in frame `frame` of `frameCount` (0-based; frameCount ≥ 1):
/// t = frame/(frameCount − 1), so frame 0 is exactly FROM and the last frame
/// exactly TO; one frame is FROM. Logarithmic steps give the geometric mean
/// √(FROM·TO) in the middle frame of an odd count.
double animatedValue(const AnimatedParameter& p, int frame, int frameCount);

}  // namespace lightlab
