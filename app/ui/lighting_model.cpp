#include "ui/panels.hpp"

#include "lightlab/exponent_match.hpp"

namespace lightlab {

namespace {

bool matched(const Scene& scene, const UiState& ui) {
  return ui.matchHighlight && scene.lighting.model == LightingModel::BlinnPhong;
}

void keepSizes(const Scene& scene, UiState& ui) {
  ui.phongShininess.resize(scene.objects.size(), 0.0f);
}

}  // namespace

float phongShininess(const Scene& scene, const UiState& ui, std::size_t index) {
  if (matched(scene, ui) && index < ui.phongShininess.size()) {
    return ui.phongShininess[index];
  }
  return scene.objects[index].material.shininess;
}

void setPhongShininess(Scene& scene, UiState& ui, std::size_t index, float alpha) {
  keepSizes(scene, ui);
  if (matched(scene, ui)) {
    ui.phongShininess[index] = alpha;
    scene.objects[index].material.shininess = static_cast<float>(matchedBlinnPhongExponent(alpha));
  } else {
    scene.objects[index].material.shininess = alpha;
  }
}

void setLightingModel(Scene& scene, UiState& ui, LightingModel model) {
  if (scene.lighting.model == model) {
    return;
  }
  keepSizes(scene, ui);
  std::vector<float> alphas;
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    alphas.push_back(phongShininess(scene, ui, i));
  }
  scene.lighting.model = model;
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    setPhongShininess(scene, ui, i, alphas[i]);
  }
}

void setMatchHighlight(Scene& scene, UiState& ui, bool on) {
  if (ui.matchHighlight == on) {
    return;
  }
  keepSizes(scene, ui);
  std::vector<float> alphas;
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    alphas.push_back(phongShininess(scene, ui, i));
  }
  ui.matchHighlight = on;
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    setPhongShininess(scene, ui, i, alphas[i]);
  }
}

void resetSceneUiState(UiState& ui) {
  ui.selectedObject = 0;
  ui.matchHighlight = false;
  ui.phongShininess.clear();
  ui.activeLight.reset();
}

}  // namespace lightlab
