#pragma once

#include "lightlab/lesson.hpp"

#include <optional>
#include <string_view>
#include <vector>

namespace lightlab {

/// A lesson that ships with LightLab, opened as `builtin:ID` like a
/// built-in scene.
struct BuiltinLesson {
  std::string_view id;     ///< e.g. "lesson-lighting"
  std::string_view title;  ///< as the viewer's menu shows it (English: show it through i18n::tr)
  Lesson lesson;
};

/// All built-in lessons.
const std::vector<BuiltinLesson>& builtinLessons();

/// The lesson with `id`, or nullopt. Built-in challenges
/// (builtin_challenges.hpp) are found here too, as lessons of one step.
std::optional<Lesson> findBuiltinLesson(std::string_view id);

}  // namespace lightlab
