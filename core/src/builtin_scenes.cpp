#include "lightlab/builtin_scenes.hpp"

#include <utility>

#include "lightlab/exponent_match.hpp"
#include "lightlab/translation.hpp"

namespace lightlab {

namespace {

// The slides' examples shade per vertex with ambient + diffuse only (their
// vertex shaders have no specular term): k_s = 0. Their "ambient 0.2" is the
// light's L_a with the red cube's colour as k_a and k_d.
Material slidesRedCube() {
  Material m;
  m.ka = glm::vec3(1.0f, 0.0f, 0.0f);
  m.kd = glm::vec3(1.0f, 0.0f, 0.0f);
  m.ks = glm::vec3(0.0f);
  m.shininess = 32.0f;
  return m;
}

Light whiteLight(LightType type) {
  Light l;
  l.type = type;
  l.position = glm::vec3(0.0f, 3.0f, 4.0f);
  l.direction = glm::vec3(0.0f, 3.0f, 4.0f);
  l.ambient = glm::vec3(0.2f);
  l.diffuse = glm::vec3(1.0f);
  l.specular = glm::vec3(1.0f);
  return l;
}

// Both slide examples: perspective 30°, near 1, far 100, looking at the
// origin; per-vertex shading; one white light; the red cube placed by
// `transforms`. Only the eye, the light's kind and the transforms differ.
Scene slidesCubeScene(glm::vec3 eye, LightType light, TransformStack transforms) {
  Scene s;
  s.camera.eye = eye;
  s.camera.target = {0.0f, 0.0f, 0.0f};
  s.camera.fovyDeg = 30.0f;
  s.camera.nearPlane = 1.0f;
  s.camera.farPlane = 100.0f;
  s.lighting.shading = ShadingMode::Vertex;
  s.lights = {whiteLight(light)};
  SceneObject cube;
  cube.mesh = BuiltinMesh::Cube;
  cube.transforms = std::move(transforms);
  cube.material = slidesRedCube();
  s.objects = {cube};
  return s;
}

Scene slidesTranslatedRotatedCube() {
  return slidesCubeScene({-7.0f, 2.5f, 6.0f}, LightType::Directional,
                         {Translate{{0.0f, 1.0f, 0.0f}}, Rotate{90.0f, {0.0f, 0.0f, 1.0f}}});
}

Scene slidesPointLightedCube() {
  return slidesCubeScene({6.0f, 6.0f, 14.0f}, LightType::Point, {Rotate{90.0f, {0.0f, 1.0f, 0.0f}}});
}

Scene phongSphere() {
  Scene s;
  s.camera.eye = {0.0f, 1.5f, 6.0f};
  s.camera.target = {0.0f, 0.0f, 0.0f};
  s.camera.fovyDeg = 30.0f;
  s.background = glm::vec3(0.08f, 0.09f, 0.11f);
  Light key = whiteLight(LightType::Point);
  key.position = {3.0f, 4.0f, 5.0f};
  key.ambient = glm::vec3(0.15f);
  s.lights = {key};
  SceneObject sphere;
  sphere.mesh = BuiltinMesh::Sphere;
  sphere.material.ka = glm::vec3(0.2f, 0.35f, 0.8f);
  sphere.material.kd = glm::vec3(0.2f, 0.35f, 0.8f);
  sphere.material.ks = glm::vec3(1.0f);
  sphere.material.shininess = 32.0f;
  s.objects = {sphere};
  return s;
}

Scene twoLightsTorus() {
  Scene s = phongSphere();
  s.camera.eye = {0.0f, 3.0f, 5.5f};
  Light warm = whiteLight(LightType::Point);
  warm.position = {-3.0f, 2.0f, 2.0f};
  warm.ambient = glm::vec3(0.05f);
  warm.diffuse = warm.specular = glm::vec3(1.0f, 0.6f, 0.3f);
  warm.attenuation = {1.0f, 0.05f, 0.02f};
  Light cool = whiteLight(LightType::Directional);
  cool.direction = {1.0f, 1.0f, 0.5f};
  cool.ambient = glm::vec3(0.05f);
  cool.diffuse = cool.specular = glm::vec3(0.3f, 0.5f, 1.0f);
  s.lights = {warm, cool};
  SceneObject torus;
  torus.mesh = BuiltinMesh::Torus;
  torus.transforms = {Rotate{30.0f, {1.0f, 0.0f, 0.0f}}, Scale{{1.5f, 1.5f, 1.5f}}};
  torus.material.ka = glm::vec3(0.9f);
  torus.material.kd = glm::vec3(0.7f);
  torus.material.ks = glm::vec3(0.8f);
  torus.material.shininess = 64.0f;
  s.objects = {torus};
  return s;
}

// Ten spheres, α = 1 … 1000, in a 5 × 2 grid read like text (a grid fits a
// 16:9 handout better than one long row). One directional light and a distant
// camera give every sphere the same light and nearly the same view, so only α
// differs. k_a and k_d have no red: the red channel is the specular term
// alone, so the highlight's size can be measured on the image.
Scene shininessSweep(LightingModel model) {
  Scene s;
  s.background = glm::vec3(0.08f, 0.09f, 0.11f);
  s.camera.eye = {0.0f, 0.0f, 40.0f};
  s.camera.target = {0.0f, 0.0f, 0.0f};
  // Wide enough for the grid and its labels in the viewer's default view
  // (about 4:3 beside the panels), not only in a 16:9 render.
  s.camera.fovyDeg = 14.5f;
  s.camera.nearPlane = 30.0f;
  s.camera.farPlane = 50.0f;
  s.lighting.model = model;
  Light key = whiteLight(LightType::Directional);
  key.direction = {0.6f, 0.8f, 1.6f};
  key.ambient = glm::vec3(0.15f);
  s.lights = {key};
  s.objects.clear();
  for (std::size_t i = 0; i < std::size(kShininessSweep); ++i) {
    SceneObject sphere;
    sphere.mesh = BuiltinMesh::Sphere;
    const float column = static_cast<float>(i % 5) - 2.0f;
    const float row = i < 5 ? 1.0f : -1.0f;
    sphere.transforms = {Translate{{2.5f * column, 1.3f * row, 0.0f}}};
    sphere.material.ka = glm::vec3(0.0f, 0.25f, 0.6f);
    sphere.material.kd = glm::vec3(0.0f, 0.25f, 0.6f);
    sphere.material.ks = glm::vec3(1.0f);
    const double alpha = kShininessSweep[i];
    sphere.material.shininess =
        static_cast<float>(model == LightingModel::Phong ? alpha : matchedBlinnPhongExponent(alpha));
    s.objects.push_back(sphere);
  }
  return s;
}

std::vector<BuiltinScene> makeBuiltins() {
  return {
      {"default", i18n::trNoop("Phong sphere"),
       i18n::trNoop("A blue sphere under one white point light: a clear specular highlight"), phongSphere()},
      {"slides-translated-rotated-cube", i18n::trNoop("Lighted translated-rotated cube"),
       i18n::trNoop(
           "Slides: translate (0,1,0) then rotate 90° about z; directional light towards (0,3,4); per vertex, k_s = 0"),
       slidesTranslatedRotatedCube()},
      {"slides-translated-rotated-cube-specular", i18n::trNoop("Lighted translated-rotated cube + specular"),
       i18n::trNoop("The same with the specular term added (k_s = 1, α = 32)"),
       withSpecularTerm(slidesTranslatedRotatedCube())},
      {"slides-point-lighted-cube", i18n::trNoop("Point-lighted cube"),
       i18n::trNoop("Slides: rotate 90° about y; white point light at (0,3,4); per vertex, k_s = 0"),
       slidesPointLightedCube()},
      {"slides-point-lighted-cube-specular", i18n::trNoop("Point-lighted cube + specular"),
       i18n::trNoop("The same with the specular term added (k_s = 1, α = 32)"),
       withSpecularTerm(slidesPointLightedCube())},
      {"two-lights-torus", i18n::trNoop("Two coloured lights on a torus"),
       i18n::trNoop("A warm attenuated point light and a cool directional light"), twoLightsTorus()},
      {"shininess-sweep", i18n::trNoop("Shininess sweep (Phong)"),
       i18n::trNoop("Ten spheres, α = 1, 2, 5, 10, 20, 50, 100, 200, 500, 1000: the highlight shrinks as α grows"),
       shininessSweep(LightingModel::Phong)},
      {"shininess-sweep-blinn", i18n::trNoop("Shininess sweep (Blinn-Phong, matched)"),
       i18n::trNoop("The same spheres in Blinn-Phong with the matched exponents e'(α): the same highlight sizes"),
       shininessSweep(LightingModel::BlinnPhong)},
  };
}

}  // namespace

const std::vector<BuiltinScene>& builtinScenes() {
  static const std::vector<BuiltinScene> scenes = makeBuiltins();
  return scenes;
}

std::optional<Scene> findBuiltinScene(std::string_view id) {
  for (const BuiltinScene& b : builtinScenes()) {
    if (b.id == id) {
      return b.scene;
    }
  }
  return std::nullopt;
}

Scene defaultScene() {
  return phongSphere();
}

Scene withSpecularTerm(Scene scene) {
  for (SceneObject& o : scene.objects) {
    o.material.ks = glm::vec3(1.0f);
    o.material.shininess = 32.0f;
  }
  return scene;
}

}  // namespace lightlab
