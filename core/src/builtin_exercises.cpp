#include "lightlab/builtin_exercises.hpp"

#include <array>
#include <stdexcept>
#include <string>

namespace lightlab {

namespace {

// The slides' order: the PointLightedCube shader, the normal matrix, the
// specular term, attenuation, Blinn-Phong. Written in the exercise format
// itself, so a built-in is read by the same rules as a lecturer's file and
// doubles as an example of it (docs/exercise-format.md). Each case's scene
// is made to catch one classic mistake, and its hint names that mistake;
// the cases come in an order where a solution with one of the mistakes
// passes the cases before it (tests/exercises checks both).

constexpr std::string_view kPointLight = R"json({
  "version": 1,
  "id": "exercise-point-light",
  "title": "A point light, per vertex",
  "task": "Write the colour a point light gives a vertex, as the slides' PointLightedCube vertex shader computes it: the ambient term ka * ambientLight plus the diffuse term kd * lightColor * max(n.l, 0).\nFor a point light, l is the unit vector from the surface point p to the light's position, a different direction at every vertex.\nn is the unit world-space normal; p and lightPosition are world-space points. No specular term, no attenuation here.",
  "replaces": "pointLightColor",
  "stub": "// The ambient + diffuse colour that a point light at lightPosition gives\n// the surface point p with unit normal n.\nvec3 pointLightColor(vec3 p, vec3 n, vec3 lightPosition, vec3 lightColor, vec3 ambientLight, vec3 kd, vec3 ka) {\n  vec3 l = vec3(0.0, 1.0, 0.0);  // TODO: the direction to the light\n  return ka * ambientLight + kd * lightColor * max(dot(n, l), 0.0);\n}\n",
  "cases": [
    {
      "name": "a point light close above a floor",
      "scene": {
        "background": [0.1, 0.1, 0.12],
        "camera": {"eye": [0, 5, 6], "target": [0, 0, 0], "fovy_deg": 40},
        "lighting": {"shading": "vertex"},
        "lights": [{"type": "point", "position": [1.5, 1, 0.5], "ambient": 0.1, "diffuse": 1, "specular": 0}],
        "objects": [{"mesh": "plane", "transforms": [{"scale": [3, 1, 3]}],
                     "material": {"ka": [0.9, 0.9, 0.9], "kd": [0.9, 0.9, 0.9], "ks": 0}}]
      },
      "hint": "the light's direction must be taken from the surface point: l = normalize(lightPosition - p), not normalize(lightPosition), which is the direction from the origin"
    },
    {
      "name": "the slides' point-lighted cube, its unlit faces too",
      "scene": "builtin:slides-point-lighted-cube",
      "set": ["camera.eye=[-6, -4, -8]", "lights[0].ambient=0.3"],
      "hint": "fails where the surface faces away from the light: the diffuse term is max(n.l, 0), never negative, so the unlit side keeps its ambient colour"
    },
    {
      "name": "coloured light and a material with different ka and kd",
      "scene": {
        "background": [0.1, 0.1, 0.12],
        "camera": {"eye": [0, 1.5, 6], "target": [0, 0, 0], "fovy_deg": 30},
        "lighting": {"shading": "vertex"},
        "lights": [{"type": "point", "position": [3, 4, 5], "ambient": [0.3, 0.2, 0.1], "diffuse": [1, 0.8, 0.5], "specular": 0}],
        "objects": [{"mesh": "sphere", "material": {"ka": [0.2, 0.6, 0.9], "kd": [0.9, 0.5, 0.1], "ks": 0}}]
      },
      "hint": "the colours differ: the ambient term is ka * ambientLight and the diffuse term kd * lightColor * max(n.l, 0), each light colour with its own coefficient"
    }
  ]
})json";

constexpr std::string_view kNormalMatrix = R"json({
  "version": 1,
  "id": "exercise-normal-matrix",
  "title": "The normal matrix",
  "task": "Write the unit world-space normal of the object-space normal `normal` of a vertex of an object drawn with the model matrix modelMatrix.\nA normal is not a point: it must stay perpendicular to the surface, which M itself does not keep when the object is scaled non-uniformly. Use the normal matrix, the inverse transpose of M's upper 3x3.\nReturn a vector of length 1: here nothing normalises it after you.",
  "replaces": "worldNormal",
  "stub": "// The unit world-space normal of the object-space normal `normal`.\nvec3 worldNormal(mat4 modelMatrix, vec3 normal) {\n  return normal;  // TODO: transform it into world space\n}\n",
  "cases": [
    {
      "name": "a rotated and translated cube",
      "scene": "builtin:slides-translated-rotated-cube-specular",
      "hint": "the normal must turn with the object: transform it into world space with the normal matrix, the inverse transpose of the model matrix's upper 3x3"
    },
    {
      "name": "a uniformly scaled sphere, shaded per vertex",
      "scene": "builtin:default",
      "set": ["objects[0].transforms=[{\"scale\":[1.6,1.6,1.6]}]", "camera.eye=[0,1.5,9]"],
      "shading": "vertex",
      "hint": "the normal must have length 1: normalise it after the normal matrix (under a scale (M^-1)^T n is longer or shorter, and per-vertex shading uses it as it is)"
    },
    {
      "name": "a non-uniform scale after a rotation",
      "scene": "builtin:slides-translated-rotated-cube-specular",
      "set": ["objects[0].transforms=[{\"scale\":[2,0.5,1]},{\"rotate\":{\"angle_deg\":45,\"axis\":[0,0,1]}}]", "lighting.shading=\"fragment\""],
      "hint": "fails when the object is scaled non-uniformly after a rotation: the normal needs the inverse transpose of the model matrix, (M^-1)^T, not M itself"
    }
  ]
})json";

constexpr std::string_view kPhongSpecular = R"json({
  "version": 1,
  "id": "exercise-phong-specular",
  "title": "The Phong specular term",
  "task": "Write Phong's specular factor for unit vectors n (the normal), l (to the light) and v (to the eye): max(r.v, 0)^alpha, where r = reflect(-l, n) = 2 (n.l) n - l is l mirrored about n.\nOn the unlit side, where n.l <= 0, there is no highlight: return 0 there.\nThe shader multiplies your factor by ks and the light's specular colour.",
  "replaces": "specularTerm",
  "stub": "// Phong's specular factor max(r.v, 0)^alpha; 0 where n.l <= 0.\nfloat specularTerm(vec3 n, vec3 l, vec3 v, float alpha) {\n  return 0.0;  // TODO\n}\n",
  "cases": [
    {
      "name": "the highlight, close up",
      "scene": "builtin:default",
      "set": ["camera.fovy_deg=8", "camera.target=[0.22,0.42,0.88]"],
      "hint": "the highlight differs in size or place: Phong's term is max(r.v, 0)^alpha with r = reflect(-l, n) = 2 (n.l) n - l (n.h is Blinn-Phong's)"
    },
    {
      "name": "a light behind the sphere, at the edge of the lit side",
      "scene": "builtin:default",
      "set": ["lights[0].position=[6,1,-4]", "objects[0].material.shininess=8"],
      "hint": "fails where n.l <= 0: the highlight must be 0 on the unlit side"
    },
    {
      "name": "the whole sphere, the light beside the eye",
      "scene": "builtin:default",
      "set": ["lights[0].position=[0.5,1.5,6]", "objects[0].material.shininess=5"],
      "hint": "fails where r.v < 0: clamp before the exponent, max(r.v, 0)^alpha (pow of a negative number is undefined in GLSL)"
    }
  ]
})json";

constexpr std::string_view kAttenuation = R"json({
  "version": 1,
  "id": "exercise-attenuation",
  "title": "Attenuation of a point light",
  "task": "A point light grows weaker with the distance d from it: its diffuse and specular terms are multiplied by the attenuation 1 / (a + b d + c d^2), with abc = (a, b, c) the light's coefficients.\nThe ambient term stands for light that has bounced around the room: it is not attenuated.\nWrite the light's share of the colour from its three terms as computed without attenuation.",
  "replaces": "attenuatedLight",
  "stub": "// A point light's share at distance d: its ambient, diffuse and specular\n// terms (computed without attenuation), attenuated as the equation says.\nvec3 attenuatedLight(vec3 ambient, vec3 diffuse, vec3 specular, vec3 abc, float d) {\n  return ambient + diffuse + specular;  // TODO: attenuate\n}\n",
  "cases": [
    {
      "name": "1/(a + b d + c d^2) on a matte floor",
      "scene": {
        "background": [0.1, 0.1, 0.12],
        "camera": {"eye": [0, 6, 7], "target": [0, 0, 0], "fovy_deg": 45},
        "lights": [{"type": "point", "position": [-1, 1.2, 0], "ambient": 0, "diffuse": 1, "specular": 0,
                    "attenuation": [0.5, 0.3, 0.4]}],
        "objects": [{"mesh": "plane", "transforms": [{"scale": [4, 1, 4]}],
                     "material": {"ka": 0.8, "kd": 0.9, "ks": 0}}]
      },
      "hint": "the attenuation differs: it is 1 / (a + b d + c d^2) with (a, b, c) = abc and d the distance from the surface point to the light"
    },
    {
      "name": "a strong ambient light far from the object",
      "scene": {
        "background": [0.1, 0.1, 0.12],
        "camera": {"eye": [0, 1.5, 6], "target": [0, 0, 0], "fovy_deg": 30},
        "lights": [{"type": "point", "position": [3, 4, 5], "ambient": 0.6, "diffuse": 1, "specular": 0,
                    "attenuation": [1, 0.1, 0.05]}],
        "objects": [{"mesh": "sphere", "material": {"ka": [0.2, 0.35, 0.8], "kd": [0.2, 0.35, 0.8], "ks": 0}}]
      },
      "hint": "fails where the ambient term is attenuated: attenuation applies to the diffuse and specular terms only; the ambient term stays as it is"
    },
    {
      "name": "a highlight under an attenuated light",
      "scene": "builtin:default",
      "set": ["lights[0].attenuation=[1,0.1,0.05]"],
      "hint": "the highlight differs: the specular term is attenuated too, as the diffuse term is"
    }
  ]
})json";

constexpr std::string_view kBlinnPhong = R"json({
  "version": 1,
  "id": "exercise-blinn-phong",
  "title": "The Blinn-Phong specular term",
  "task": "Write Blinn-Phong's specular factor for unit vectors n (the normal), l (to the light) and v (to the eye): max(n.h, 0)^alpha, with the halfway vector h = (l + v) / |l + v|, the unit vector halfway between l and v.\nOn the unlit side, where n.l <= 0, there is no highlight: return 0 there.",
  "replaces": "blinnPhongTerm",
  "stub": "// Blinn-Phong's specular factor max(n.h, 0)^alpha; 0 where n.l <= 0.\nfloat blinnPhongTerm(vec3 n, vec3 l, vec3 v, float alpha) {\n  return 0.0;  // TODO\n}\n",
  "cases": [
    {
      "name": "the highlight, close up",
      "scene": "builtin:default",
      "set": ["lighting.model=\"blinn-phong\"", "objects[0].material.shininess=128", "camera.fovy_deg=8", "camera.target=[0.22,0.42,0.88]"],
      "hint": "the highlight differs in size or place: Blinn-Phong's term is max(n.h, 0)^alpha with the unit halfway vector h = normalize(l + v) (r.v is Phong's)"
    },
    {
      "name": "a light behind the sphere, at the edge of the lit side",
      "scene": "builtin:default",
      "set": ["lighting.model=\"blinn-phong\"", "lights[0].position=[6,1,-4]", "objects[0].material.shininess=8"],
      "hint": "fails where n.l <= 0: the highlight must be 0 on the unlit side"
    }
  ]
})json";

std::vector<BuiltinExercise> makeBuiltins() {
  std::vector<BuiltinExercise> out;
  for (const std::string_view text : {kPointLight, kNormalMatrix, kPhongSpecular, kAttenuation, kBlinnPhong}) {
    ExerciseParseResult parsed = parseExercise(text, "builtin exercise", {});
    if (!parsed.ok()) {
      // A bug in the texts above, caught by tests/exercises.
      throw std::logic_error(parsed.describe());
    }
    out.push_back({"", std::move(*parsed.exercise)});
  }
  for (BuiltinExercise& b : out) {
    b.id = b.exercise.id;
  }
  return out;
}

}  // namespace

const std::vector<BuiltinExercise>& builtinExercises() {
  static const std::vector<BuiltinExercise> exercises = makeBuiltins();
  return exercises;
}

std::optional<Exercise> findBuiltinExercise(std::string_view id) {
  for (const BuiltinExercise& b : builtinExercises()) {
    if (b.id == id) {
      return b.exercise;
    }
  }
  return std::nullopt;
}

}  // namespace lightlab
