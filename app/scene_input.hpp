#pragma once

#include "lightlab/lesson.hpp"
#include "lightlab/scene_json.hpp"

#include <filesystem>
#include <optional>
#include <string_view>
#include <vector>

namespace lightlab {

inline constexpr std::string_view kBuiltinPrefix = "builtin:";

/// Loads a scene from a scene file (.json) or from a PNG that LightLab wrote
/// (its lightlab:scene chunk). A PNG without the chunk is an error that says
/// so. Used by `lightlab render`, `lightlab FILE` and drops on the window.
/// `builtin:ID` names one of core's built-in scenes instead of a file.
SceneParseResult loadSceneInput(const std::filesystem::path& path, const std::vector<SceneOverride>& overrides = {});

/// The lesson `path` names, read; nullopt when it names none (a scene, a
/// model, a PNG, a file that cannot be read: the scene reader says why):
/// builtin:ID of a built-in lesson, or a .json file whose top level has a
/// "steps" array (docs/lesson-format.md).
std::optional<LessonParseResult> loadLessonInput(const std::filesystem::path& path);

}  // namespace lightlab
