#include "assets/material_mapping.hpp"

#include <stb_image.h>

#include <glm/common.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace lightlab::assets {

namespace {

float unit(float v) {
  return std::isnan(v) ? 0.0f : std::clamp(v, 0.0f, 1.0f);
}

}  // namespace

Material phongFromPbr(const PbrParameters& pbr) {
  const glm::vec3 base(unit(pbr.baseColor.x), unit(pbr.baseColor.y), unit(pbr.baseColor.z));
  const float metallic = unit(pbr.metallic);
  const float roughness = unit(pbr.roughness);
  Material m;
  m.kd = base;
  m.ka = base;
  m.ks = glm::mix(glm::vec3(0.04f), base, metallic);
  const double r4 = std::pow(static_cast<double>(roughness), 4.0);
  const double shininess = r4 > 0.0 ? 2.0 / r4 - 2.0 : std::numeric_limits<double>::infinity();
  m.shininess = static_cast<float>(std::clamp(shininess, 1.0, 10000.0));
  return m;
}

std::optional<glm::vec3> averageImageColour(std::span<const std::uint8_t> encoded, int maxSize, std::string* why) {
  if (encoded.empty() || encoded.size() > static_cast<std::size_t>(std::numeric_limits<int>::max())) {
    *why = "empty or too large image data";
    return std::nullopt;
  }
  const int length = static_cast<int>(encoded.size());
  int w = 0;
  int h = 0;
  int channels = 0;
  if (!stbi_info_from_memory(encoded.data(), length, &w, &h, &channels)) {
    *why = std::string("not a decodable image (") + (stbi_failure_reason() ? stbi_failure_reason() : "unknown") + ")";
    return std::nullopt;
  }
  if (w < 1 || h < 1 || w > maxSize || h > maxSize) {
    *why = std::to_string(w) + "×" + std::to_string(h) + " pixels is larger than the limit of " +
           std::to_string(maxSize) + "×" + std::to_string(maxSize);
    return std::nullopt;
  }
  int dw = 0;
  int dh = 0;
  int dc = 0;
  stbi_uc* pixels = stbi_load_from_memory(encoded.data(), length, &dw, &dh, &dc, 3);
  if (!pixels) {
    *why = std::string("decoding failed (") + (stbi_failure_reason() ? stbi_failure_reason() : "unknown") + ")";
    return std::nullopt;
  }
  if (dw != w || dh != h) {
    stbi_image_free(pixels);
    *why = "decoded size differs from the header";
    return std::nullopt;
  }
  double sum[3] = {0.0, 0.0, 0.0};
  const std::size_t count = static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
  for (std::size_t i = 0; i < count; ++i) {
    for (std::size_t c = 0; c < 3; ++c) {
      sum[c] += pixels[3 * i + c];
    }
  }
  stbi_image_free(pixels);
  const double scale = 1.0 / (255.0 * static_cast<double>(count));
  return glm::vec3(static_cast<float>(sum[0] * scale), static_cast<float>(sum[1] * scale),
                   static_cast<float>(sum[2] * scale));
}

}  // namespace lightlab::assets
