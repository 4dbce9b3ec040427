#pragma once

#include "lightlab/lesson.hpp"

#include <optional>
#include <string_view>
#include <vector>

namespace lightlab {

/// A challenge that ships with LightLab: a lesson of one step of kind
/// "challenge", opened as `builtin:ID` like a built-in scene or lesson.
struct BuiltinChallenge {
  std::string_view id;     ///< e.g. "challenge-shininess"
  std::string_view title;  ///< as the viewer's menu shows it (English: show it through i18n::tr)
  Lesson lesson;
};

/// All built-in challenges: find α; find the light's position; find a, b, c;
/// find the Blinn-Phong exponent that matches a Phong highlight.
const std::vector<BuiltinChallenge>& builtinChallenges();

/// The challenge with `id` as a one-step lesson, or nullopt.
std::optional<Lesson> findBuiltinChallenge(std::string_view id);

}  // namespace lightlab
