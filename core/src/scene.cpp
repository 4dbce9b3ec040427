#include "lightlab/scene.hpp"

namespace lightlab {

ShadingInputs shadingInputsFor(const Scene& scene, const SceneObject& object) {
  ShadingInputs inputs;
  inputs.model = scene.lighting.model;
  inputs.normalisation = scene.lighting.normalisation;
  inputs.material = &object.material;
  inputs.lights = scene.lights;
  inputs.eye = scene.camera.eye;
  return inputs;
}

}  // namespace lightlab
