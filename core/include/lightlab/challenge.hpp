#pragma once

// A challenge: "match the target". A target image is rendered from hidden
// values of named scene parameters (a key path such as
// objects[0].material.shininess or lights[0].position); the student moves
// only those parameters until their view matches it. The lesson format
// carries a challenge as a step of kind "challenge" (docs/lesson-format.md);
// this is the data and the scene arithmetic the viewer and the tests share.

#include "lightlab/scene.hpp"
#include "lightlab/scene_json.hpp"
#include "lightlab/text_translations.hpp"

#include <glm/vec3.hpp>

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace lightlab {

/// One parameter the student may move.
struct ChallengeParameter {
  std::string keyPath;                 ///< as for --set: objects[0].material.shininess
  std::string label;                   ///< what the slider says ("α"); the key path when the file gives none
  TextTranslations labelTranslations;  ///< the label's own translations (text_translations.hpp)
  int components = 1;                  ///< 1 (a number) or 3 (a vector: a position, RGB, a, b, c)
  glm::vec3 hidden{0.0f};              ///< the answer (components beyond `components` are 0)
  float min = 0.0f;                    ///< the slider's range, for every component
  float max = 1.0f;
  bool logarithmic = false;  ///< the slider moves in log space
  friend bool operator==(const ChallengeParameter&, const ChallengeParameter&) = default;
};

struct Challenge {
  std::vector<ChallengeParameter> parameters;  ///< at least one
  /// Applied to the target after the hidden values, when the target differs
  /// from the student's scene in more than the parameters: the Blinn-Phong
  /// exponent challenge renders its target with Phong at α
  /// (["lighting.model=phong", "objects[0].material.shininess=32"]).
  std::vector<SceneOverride> targetSet;
  friend bool operator==(const Challenge&, const Challenge&) = default;
};

/// The value at `keyPath` in `scene` (as its JSON has it): a number as one
/// component, an array of three numbers as three; nullopt when the path
/// names nothing or something else (a string, an object), and then
/// `whyNot`, when given, says which.
struct ParameterValue {
  int components = 1;
  glm::vec3 value{0.0f};
  friend bool operator==(const ParameterValue&, const ParameterValue&) = default;
};
std::optional<ParameterValue> readParameter(const Scene& scene, std::string_view keyPath,
                                            std::string* whyNot = nullptr);

/// The slider's range the parameters table gives for the last key of
/// `keyPath` (shininess, ks, attenuation...), or nullopt for one it has
/// none for (a position: the lesson's author gives the range).
struct ParameterSlider {
  float min = 0.0f;
  float max = 1.0f;
  bool logarithmic = false;
};
std::optional<ParameterSlider> defaultSlider(std::string_view keyPath);

/// The override that writes `value` (its first `components`) at `keyPath`.
SceneOverride parameterOverride(std::string_view keyPath, int components, glm::vec3 value);

/// `scene` with every parameter at its hidden value: what the student's
/// scene is once they found the answer.
SceneParseResult challengeAnswer(const Scene& scene, const Challenge& challenge);

/// The target the student matches: `scene` (their scene as it is now, so
/// that the camera and anything else they may change follow) with the
/// hidden values, then the challenge's targetSet.
SceneParseResult challengeTarget(const Scene& scene, const Challenge& challenge);

/// How close the student is: what the viewer shows and the tests check.
struct ChallengeScore {
  double shareWithin = 0.0;     ///< of the view's pixels, those within 3/255 of the target (0..1)
  double meanDifference = 0.0;  ///< mean of the largest R/G/B difference per pixel, 0..255
  /// The share the hidden values themselves reach: 1 when the target is the
  /// answer's scene, less when targetSet makes it differ (Blinn-Phong at e'
  /// against Phong at α cannot match every pixel).
  double bestShare = 1.0;
  /// At least as close as the answer: the "Matched!" state.
  bool matched() const { return shareWithin >= bestShare; }
};

}  // namespace lightlab
