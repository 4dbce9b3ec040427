#pragma once

#include "lightlab/scene.hpp"
#include "lightlab/scene_json.hpp"

#include <glm/vec3.hpp>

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

/// `--orbit light:K` (light K once around the objects' centre, about the
/// vertical) or `--orbit camera` (the eye once about the target, about the
/// camera's up).
struct OrbitSpec {
  bool camera = false;
  int light = 0;  ///< when !camera
  friend bool operator==(const OrbitSpec&, const OrbitSpec&) = default;
};

/// Parses "light:K" (K = 0, 1, ...) or "camera"; nullopt for anything else.
std::optional<OrbitSpec> parseOrbitSpec(std::string_view text);

/// Everything an animation changes, frame by frame: what `lightlab render
/// --animate/--orbit` parses and what the viewer's export dialog builds.
struct AnimationPlan {
  std::vector<AnimatedParameter> parameters;  ///< all run together
  std::vector<OrbitSpec> orbits;
  int frames = 60;
};

/// The `--set` overrides that make frame `frame` of `scene` (the scene as
/// written, with any --set applied): each parameter's value, each light
/// orbit's position (a point light, turned about the vertical through
/// `centre`, the objects' world centre, which the caller computes from the
/// meshes) or direction (a directional light, turned about the vertical),
/// and the camera orbit's eye. The values are the shortest text that reads
/// back as the same number, so parsing the scene with these overrides gives
/// the frame's scene, validated by the scene rules with each key path named,
/// and a still rendered with `--set` of the same text is the same scene.
/// An orbit of a light the scene does not have is skipped (the caller
/// reports it: see orbitLightMissing).
std::vector<SceneOverride> animationFrameOverrides(const AnimationPlan& plan, const Scene& scene,
                                                   const glm::vec3& centre, int frame);

/// The first light orbit of `plan` whose light `scene` lacks, if any.
std::optional<int> orbitLightMissing(const AnimationPlan& plan, const Scene& scene);

}  // namespace lightlab
