#include "ui/material_presets.hpp"

#include "lightlab/translation.hpp"

#include <glm/common.hpp>

#include <algorithm>
#include <array>

namespace lightlab {

namespace {
// Names and descriptions in English, marked for the catalogs; shown through tr().
using i18n::trNoop;
constexpr std::array<MaterialPreset, 4> kPresets{{
    {trNoop("Plastic"), trNoop("Coloured diffuse, white highlight of medium size (alpha 32)"), 1.0f, 1.0f, 0.6f, false,
     32.0f},
    {trNoop("Metal"), trNoop("Dark diffuse, highlight tinted by the colour, tight (alpha 200: the 100 to 500 range)"),
     0.35f, 0.35f, 0.9f, true, 200.0f},
    {trNoop("Chalk"), trNoop("Matte: diffuse only, no highlight"), 1.0f, 1.0f, 0.0f, false, 1.0f},
    {trNoop("Mirror-like"), trNoop("Almost no diffuse, a very sharp white highlight (alpha 3000)"), 0.08f, 0.08f, 1.0f,
     false, 3000.0f},
}};
}  // namespace

std::span<const MaterialPreset> materialPresets() {
  return kPresets;
}

Material applyPreset(const Material& current, const MaterialPreset& preset) {
  // The object's colour: kd normalised so its brightest channel is 1, so
  // applying presets one after another does not darken the colour.
  const float peak = std::max({current.kd.x, current.kd.y, current.kd.z});
  const glm::vec3 colour = peak > 1e-4f ? current.kd / peak : glm::vec3(0.8f);
  Material m = current;
  m.kd = glm::clamp(colour * preset.diffuseScale, 0.0f, 1.0f);
  m.ka = glm::clamp(colour * preset.ambientScale, 0.0f, 1.0f);
  m.ks = preset.metallic ? glm::clamp(glm::mix(glm::vec3(1.0f), colour, 0.7f) * preset.specular, 0.0f, 1.0f)
                         : glm::vec3(preset.specular);
  m.shininess = preset.shininess;
  return m;
}

}  // namespace lightlab
