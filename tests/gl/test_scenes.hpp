#pragma once

// Small scene builders shared by the GL tests: the lights, objects and camera
// of the agreement and teaching-tool scenes, so each test states only what
// it varies.

#include "lightlab/scene.hpp"

#include <glm/vec3.hpp>

#include <utility>
#include <vector>

namespace lightlab::testing {

inline Light pointLight(glm::vec3 position, glm::vec3 colour = glm::vec3(1.0f), glm::vec3 att = {1, 0, 0}) {
  Light l;
  l.type = LightType::Point;
  l.position = position;
  l.ambient = glm::vec3(0.1f);
  l.diffuse = l.specular = colour;
  l.attenuation = att;
  return l;
}

inline Light directionalLight(glm::vec3 towards, glm::vec3 colour = glm::vec3(1.0f)) {
  Light l;
  l.type = LightType::Directional;
  l.direction = towards;
  l.ambient = glm::vec3(0.1f);
  l.diffuse = l.specular = colour;
  return l;
}

/// A warm material with a white highlight of exponent `shininess`.
inline SceneObject object(BuiltinMesh mesh, TransformStack transforms = {}, float shininess = 32.0f) {
  SceneObject o;
  o.mesh = mesh;
  o.transforms = std::move(transforms);
  o.material.ka = glm::vec3(0.3f, 0.2f, 0.1f);
  o.material.kd = glm::vec3(0.7f, 0.4f, 0.3f);
  o.material.ks = glm::vec3(0.9f);
  o.material.shininess = shininess;
  return o;
}

/// The objects and lights under a 40° camera at `eye` looking at the origin.
inline Scene base(std::vector<SceneObject> objects, std::vector<Light> lights, glm::vec3 eye = {3.0f, 2.5f, 5.0f}) {
  Scene s;
  s.background = glm::vec3(0.05f, 0.1f, 0.15f);
  s.camera.eye = eye;
  s.camera.target = glm::vec3(0.0f);
  s.camera.fovyDeg = 40.0f;
  s.camera.nearPlane = 0.5f;
  s.camera.farPlane = 50.0f;
  s.objects = std::move(objects);
  s.lights = std::move(lights);
  return s;
}

}  // namespace lightlab::testing
