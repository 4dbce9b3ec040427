#pragma once

#include "lightlab/scene.hpp"

#include <optional>
#include <string_view>
#include <vector>

namespace lightlab {

/// A scene that ships with LightLab: the default, and the slides' examples
/// with their exact numbers.
struct BuiltinScene {
  std::string_view id;           ///< e.g. "slides-point-lighted-cube"; `builtin:ID` on the command line
  std::string_view title;        ///< as shown in the viewer's menu (English: show it through i18n::tr)
  std::string_view description;  ///< one line on what it shows (English: show it through i18n::tr)
  Scene scene;
};

/// The α of the "shininess-sweep" scenes' spheres, objects[0] to objects[9]
/// (the Blinn-Phong variant has matchedBlinnPhongExponent of each).
inline constexpr float kShininessSweep[] = {1, 2, 5, 10, 20, 50, 100, 200, 500, 1000};

/// All built-in scenes, the default first.
const std::vector<BuiltinScene>& builtinScenes();

/// The scene with `id`, or nullopt.
std::optional<Scene> findBuiltinScene(std::string_view id);

/// The scene the viewer opens with: a sphere with a clear Phong highlight.
Scene defaultScene();

/// The same scene with the specular term added (k_s = 1, α = 32), the
/// one-click variant of the slides' ambient + diffuse examples.
Scene withSpecularTerm(Scene scene);

}  // namespace lightlab
