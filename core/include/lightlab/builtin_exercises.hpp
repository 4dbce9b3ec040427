#pragma once

#include "lightlab/exercise.hpp"

#include <optional>
#include <string_view>
#include <vector>

namespace lightlab {

/// An exercise that ships with LightLab, named `builtin:ID` as built-in
/// scenes and lessons are.
struct BuiltinExercise {
  std::string_view id;  ///< e.g. "exercise-phong-specular"
  Exercise exercise;
};

/// All built-in exercises, in the slides' order: exercise-point-light,
/// exercise-normal-matrix, exercise-phong-specular, exercise-attenuation,
/// exercise-blinn-phong.
const std::vector<BuiltinExercise>& builtinExercises();

/// The exercise with `id`, or nullopt.
std::optional<Exercise> findBuiltinExercise(std::string_view id);

}  // namespace lightlab
