#include "lightlab/builtin_lessons.hpp"

#include "lightlab/builtin_challenges.hpp"
#include "lightlab/translation.hpp"

#include <stdexcept>

namespace lightlab {

namespace {

// The lecture's order with its exact numbers (the slides' scenes are the
// built-in scenes of the same names). Written in the lesson format itself,
// so the built-in lesson is read by the same rules as a lecturer's file and
// doubles as an example of it (docs/lesson-format.md).
constexpr std::string_view kLightingLesson = R"json({
  "version": 1,
  "title": "Lighting, step by step",
  "steps": [
    {
      "title": "The point-lighted cube",
      "scene": "builtin:slides-point-lighted-cube",
      "notes": "The slides' PointLightedCube: a red cube, rotated 90° about y, under a white point light at (0, 3, 4), shaded per vertex.\nAmbient + diffuse only: k_a L_a + k_d L_d max(n·l, 0), with l pointing from each vertex to the light."
    },
    {
      "title": "Normals transformed with M",
      "scene": "builtin:slides-translated-rotated-cube",
      "set": ["objects[0].transforms=[{\"scale\":[2,0.5,1]},{\"rotate\":{\"angle_deg\":45,\"axis\":[0,0,1]}}]"],
      "tools": {"open": ["normals"], "normal_matrix": "model", "vertex_normals": true},
      "notes": "The slides' cube rotated 45° about z, then scaled (2, 0.5, 1): M = S·R, a scale after a rotation.\nTransforming the normals with the model matrix M tilts them off the faces: the shading is wrong."
    },
    {
      "title": "Normals with the normal matrix (M⁻¹)ᵀ",
      "scene": "builtin:slides-translated-rotated-cube",
      "set": ["objects[0].transforms=[{\"scale\":[2,0.5,1]},{\"rotate\":{\"angle_deg\":45,\"axis\":[0,0,1]}}]"],
      "tools": {"open": ["normals"], "normal_matrix": "inverse-transpose", "vertex_normals": true},
      "notes": "The same cube with the normal matrix, the inverse transpose of M: the normals stay perpendicular to the faces.\nWith rotations, translations and uniform scales only, (M⁻¹)ᵀ has M's directions: the difference needs a non-uniform scale after a rotation."
    },
    {
      "title": "A point light: l changes across the surface",
      "scene": "builtin:slides-point-lighted-cube",
      "tools": {"open": ["probe"], "probe": {"object": 0, "point": [-1, 0.3, 0.3]}},
      "notes": "For a point light, l = normalize(light position − surface point): a different direction at every point.\nClick elsewhere on the cube to move the probe and watch l turn."
    },
    {
      "title": "A directional light: one l for every point",
      "scene": "builtin:slides-translated-rotated-cube",
      "tools": {"open": ["probe"], "probe": {"object": 0, "point": [0.3, 0.3, 1]}},
      "notes": "A directional light (towards (0, 3, 4)) has the same l everywhere: a flat face is lit evenly."
    },
    {
      "title": "The Phong specular term",
      "scene": "builtin:default",
      "tools": {"terms": "specular"},
      "notes": "k_s L_s max(r·v, 0)^α alone, with r = reflect(−l, n): the highlight where the reflected light points at the eye.\nα = 32 here."
    },
    {
      "title": "α from 1 to 1000",
      "scene": "builtin:shininess-sweep",
      "tools": {"open": ["explorer"]},
      "notes": "α = 1, 2, 5, 10, 20, 50, 100, 200, 500, 1000: the larger α, the smaller and sharper the highlight.\nThe explorer plots max(cos ψ, 0)^α against the angle ψ between r and v."
    },
    {
      "title": "Distance attenuation 1/(a + b·d + c·d²)",
      "scene": "builtin:default",
      "set": [
        "objects[0].mesh=\"plane\"",
        "objects[0].transforms=[{\"scale\":[4,1,4]}]",
        "lights[0].position=[0,1,0]",
        "lights[0].attenuation=[1,0.35,0.44]",
        "camera.eye=[0,6,8]"
      ],
      "notes": "A point light 1 above a plane with a = 1, b = 0.35, c = 0.44: the light falls off with the distance d.\nTry a = 1, b = c = 0 (no attenuation) in the Lights panel, then Teach > Comparisons > Attenuation to see the factor alone."
    },
    {
      "title": "The halfway vector h = (l + v)/|l + v|",
      "scene": "builtin:default",
      "set": ["lighting.model=\"blinn-phong\""],
      "tools": {"open": ["probe"], "probe": {"object": 0, "point": [0.62, 0.35, 0.7]}},
      "notes": "Blinn-Phong replaces max(r·v, 0)^α by max(n·h, 0)^e: h is halfway between l and v.\nThe probe draws n, l, v, r and h at a point of the highlight."
    },
    {
      "title": "The same exponent: Blinn-Phong's highlight is larger",
      "scene": "builtin:default",
      "set": ["lights[0].position=[0,4,5]"],
      "tools": {"split": "models", "matched": false},
      "notes": "The light above the eye puts the highlight on the divider. Left Phong with α = 32, right Blinn-Phong with e = 32: the angle between n and h is about half the angle between r and v, so the same exponent gives a larger highlight."
    },
    {
      "title": "The matched exponent e'(α)",
      "scene": "builtin:default",
      "set": ["lights[0].position=[0,4,5]"],
      "tools": {"split": "models", "matched": true},
      "notes": "Blinn-Phong with the exponent that matches Phong's highlight size: e' ≈ 4α (128.7 for α = 32).\nThe difference view (Teach > Comparisons) shows where the two still differ."
    }
  ]
})json";

std::vector<BuiltinLesson> makeBuiltins() {
  LessonParseResult parsed = parseLesson(kLightingLesson, "builtin:lesson-lighting", {});
  if (!parsed.ok()) {
    // A bug in the text above, caught by tests/core/lesson_test.cpp.
    throw std::logic_error("builtin:lesson-lighting: " + parsed.describe());
  }
  return {{"lesson-lighting", i18n::trNoop("Lighting, step by step"), std::move(*parsed.lesson)}};
}

}  // namespace

const std::vector<BuiltinLesson>& builtinLessons() {
  static const std::vector<BuiltinLesson> lessons = makeBuiltins();
  return lessons;
}

std::optional<Lesson> findBuiltinLesson(std::string_view id) {
  for (const BuiltinLesson& b : builtinLessons()) {
    if (b.id == id) {
      return b.lesson;
    }
  }
  return findBuiltinChallenge(id);  // a challenge is a lesson of one step
}

}  // namespace lightlab
