#include "labels/view_labels.hpp"

#include "lightlab/material.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cstdio>

namespace lightlab {

namespace {

constexpr unsigned int kWhite = 0xFFFFFFFFu;

// Window position of a world point, and whether it is in front of the camera
// and inside the depth range.
bool toView(const Camera& camera, Viewport viewport, const glm::vec3& world, glm::vec2* out) {
  const glm::vec3 p = project(camera, viewport, world);
  *out = glm::vec2(p.x, p.y);
  return p.z >= 0.0f && p.z <= 1.0f;
}

std::string formatted(const char* format, double a, double b = 0.0) {
  char text[96];
  std::snprintf(text, sizeof text, format, a, b);
  return text;
}

}  // namespace

glm::vec2 labelTopLeft(const ViewLabel& label, float textWidth, float textHeight, glm::vec2 viewSize) {
  float x = label.at.x;
  if (label.align == LabelAlign::Centre) {
    x -= textWidth * 0.5f;
  } else if (label.align == LabelAlign::Right) {
    x -= textWidth;
  }
  return {std::clamp(x, kLabelPadX, std::max(kLabelPadX, viewSize.x - textWidth - kLabelPadX)),
          std::clamp(label.at.y, kLabelPadY, std::max(kLabelPadY, viewSize.y - textHeight - kLabelPadY))};
}

float defaultLabelHeight(int height) {
  // The viewer draws labels at 1.4× its 16-pixel font.
  return std::max(10.0f, 22.4f * static_cast<float>(height) / 720.0f);
}

std::vector<ViewLabel> exponentLabels(const Scene& scene, const Camera& camera, Viewport viewport,
                                      std::span<const float> matchedFrom) {
  std::vector<ViewLabel> labels;
  const bool blinn = scene.lighting.model == LightingModel::BlinnPhong;
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const glm::mat4 m = scene.objects[i].modelMatrix();
    const glm::vec3 centre(m * glm::vec4(0, 0, 0, 1));
    // Just under the object's own unit extent along its y axis.
    const glm::vec3 below = centre - glm::vec3(0.0f, 1.02f * glm::length(glm::vec3(m[1])), 0.0f);
    glm::vec2 at;
    if (!toView(camera, viewport, below, &at)) {
      continue;
    }
    const double e = scene.objects[i].material.shininess;
    std::string text;
    if (blinn && i < matchedFrom.size()) {
      text = formatted("e' = %.4g (α %.4g)", e, static_cast<double>(matchedFrom[i]));
    } else {
      text = formatted(blinn ? "e = %.4g" : "α = %.4g", e);
    }
    labels.push_back({at, std::move(text), kWhite, LabelAlign::Centre});
  }
  return labels;
}

std::vector<ViewLabel> probeLabels(const ProbeReading& reading, std::size_t light, float arrowLength,
                                   const Camera& camera, Viewport viewport, float textHeight) {
  std::vector<ViewLabel> labels;
  for (const ProbeArrow& a : probeArrows(reading, light, arrowLength)) {
    glm::vec2 tip;
    if (toView(camera, viewport, a.to + 0.08f * (a.to - a.from), &tip)) {
      labels.push_back(
          {tip - glm::vec2(textHeight * 0.2f, textHeight * 0.5f), std::string(1, a.name), a.colour, LabelAlign::Left});
    }
  }
  if (light < reading.lights.size()) {
    const LightContribution& c = reading.lights[light].c;
    char angles[96];
    std::snprintf(angles, sizeof angles, "θ(n,l) %.1f°  φ(r,v) %.1f°  ψ(n,h) %.1f°",
                  static_cast<double>(c.angleNLDeg()), static_cast<double>(c.angleRVDeg()),
                  static_cast<double>(c.angleNHDeg()));
    // In the view's bottom-left corner, clear of the arrows.
    labels.push_back({glm::vec2(textHeight * 0.5f, static_cast<float>(viewport.height) - textHeight * 1.6f), angles,
                      kWhite, LabelAlign::Left});
  }
  return labels;
}

std::vector<ViewLabel> splitCaptions(const std::string& left, const std::string& right, float divider,
                                     Viewport viewport, float textHeight) {
  const float x = divider * static_cast<float>(viewport.width);
  const float y = textHeight * (0.6f / 1.4f);
  return {{glm::vec2(x - 12.0f, y), left, kWhite, LabelAlign::Right},
          {glm::vec2(x + 12.0f, y), right, kWhite, LabelAlign::Left}};
}

}  // namespace lightlab
