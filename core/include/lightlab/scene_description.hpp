#pragma once

// What the 3D view shows, in plain English, for a screen reader: the web
// page's canvas description and its polite live region (issue 23). Computed
// from the scene alone by sampling the view on a coarse grid of rays through
// core's ray cast and core's equation (raycast.hpp, shading.hpp), the same
// arithmetic the CPU reference of tests/gl compares the GPU with, so the
// words follow what the pixels show.

#include "lightlab/camera.hpp"
#include "lightlab/light.hpp"
#include "lightlab/mesh.hpp"
#include "lightlab/scene.hpp"

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace lightlab {

/// Where a highlight sits on screen relative to its object's centre, as a
/// person would say it ("up and to the right of centre").
enum class ScreenDirection { Centre, Up, UpRight, Right, DownRight, Down, DownLeft, Left, UpLeft };

/// The highlight's area as a fraction of its object's visible pixels, where
/// "the highlight" is every pixel whose specular term (of the light that makes
/// the peak) is at least half the peak's. On a sphere facing the viewer that
/// fraction is (1 − 0.5^(1/α))/2 for Phong: 0.042 at α 8, 0.011 at α 32,
/// 0.0014 at α 256. The thresholds sit between those (scene_description.cpp
/// says why), so α 8 reads "large", α 32 and α 256 "small".
enum class HighlightSize { Small, Medium, Large };
inline constexpr float kLargeHighlightFraction = 0.025f;   ///< at least this: Large (α below about 14)
inline constexpr float kMediumHighlightFraction = 0.014f;  ///< at least this: Medium (α below about 25)

/// The brightest specular highlight of one object, as sampled.
struct HighlightDescription {
  std::size_t light = 0;  ///< index into Scene::lights of the light that makes it
  ScreenDirection direction = ScreenDirection::Centre;
  bool nearEdge = false;  ///< |offset| > 0.8: the peak lies in the outer fifth of the object's screen box
  HighlightSize size = HighlightSize::Small;
  float areaFraction = 0.0f;  ///< see HighlightSize
  float peak = 0.0f;          ///< largest channel of att·ks·Ls·s^α (× normalisation) at the peak, unclamped
  /// Peak minus the centre of the object's screen box (the box of its
  /// projected vertices, parts outside the view or hidden included), in units
  /// of that box's half width and half height (so ±1 at its edges); x to the
  /// right, y *up*. Under 0.2 long it is Centre.
  glm::vec2 offset{0.0f};
};

/// One object of the scene, in words and in parts.
struct ObjectDescription {
  std::size_t index = 0;  ///< into Scene::objects
  std::string colour;     ///< the name of k_d's colour: "blue", "dark red", "grey", ...
  std::string shape;      ///< "sphere", "cube", "torus", "plane", "glTF model teapot"
  float shininess = 0.0f;
  /// False when no mesh was given for it (a glTF model the caller could not
  /// load): nothing below was computed.
  bool sampled = false;
  std::size_t visibleSamples = 0;  ///< grid rays that meet this object first; 0: out of view or hidden
  bool diffuseLit = false;         ///< some visible sample has a diffuse term (else: ambient light only)
  /// The highlight, or nullopt when none is visible: the light is behind the
  /// object, k_s or L_s is zero, or the object is out of view.
  std::optional<HighlightDescription> highlight;
  /// The clause after the name: "a small, bright highlight up and to the right of centre".
  std::string appearance;
};

struct LightDescription {
  std::size_t index = 0;  ///< into Scene::lights; the text counts from 1
  LightType type = LightType::Point;
  bool ambientOnly = false;  ///< L_d and L_s are both zero
  std::string text;          ///< "light 1 at (3, 4, 5)", "light 2 from direction (0.6, 0.8, 1.6)"
};

/// At most this many objects are described one by one; the rest are
/// summarised ("and 7 more blue spheres, α 10 to 1000").
inline constexpr std::size_t kDescribedObjects = 3;

struct SceneDescription {
  std::string name = "LightLab view";      ///< the canvas's accessible name; never changes with the scene
  std::vector<ObjectDescription> objects;  ///< every object, in scene order (also those the text summarises)
  std::vector<LightDescription> lights;    ///< every light, in scene order
  /// The whole description, e.g. "Blue sphere, Phong, α 32: a small, bright
  /// highlight up and to the right of centre; light 1 at (3, 4, 5)".
  std::string text;
};

/// The description of `scene` as drawn with its own camera at `aspect`
/// (width / height of the view). Built-in meshes are made here with the
/// default tessellation; a glTF object is named but not sampled (use the
/// overload below with the loaded mesh). With camera.frame the camera is
/// framed on the built-in objects' bounds, as the viewer does. Pure and
/// deterministic; one call on the default scene takes about 2.2 ms of CPU and
/// on the ten-sphere sweep about 9 ms (scene_description.cpp says how
/// measured): call it once a change settles, not every frame.
SceneDescription describeScene(const Scene& scene, float aspect);

/// The same with the camera the view draws with (the framed camera, when the
/// scene asks for framing) and the object-space mesh of each object as the
/// view draws it: `meshes[i]` for scene.objects[i], nullptr where there is
/// none (the object is then named but not sampled); objects past the end of
/// `meshes` count as nullptr.
SceneDescription describeScene(const Scene& scene, const Camera& camera, float aspect,
                               std::span<const TriangleMesh* const> meshes);

/// The colour name describeScene uses for a reflectance (k_d), from a small
/// fixed palette: red, orange, yellow, green, cyan, blue, purple, pink by
/// nearest hue, "dark"/"light" by lightness; grey, white or black when
/// unsaturated.
std::string colourName(const glm::vec3& rgb);

/// A number as the description writes it: at most two decimals, no trailing
/// zeros, never "-0" (32 → "32", 7.5 → "7.5", -0.001 → "0").
std::string descriptionNumber(float v);

}  // namespace lightlab
