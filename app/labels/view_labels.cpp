#include "labels/view_labels.hpp"

#include "lightlab/material.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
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

LabelPlacement placeLabel(const ViewLabel& label, float textWidth, float textHeight, glm::vec2 viewSize) {
  float room = std::max(0.0f, viewSize.x - 2.0f * kLabelPadX);
  if (label.maxWidth > 0.0f) {
    room = std::min(room, label.maxWidth);
  }
  const float shrink = textWidth > room && textWidth > 0.0f ? room / textWidth : 1.0f;
  LabelPlacement placed;
  placed.width = textWidth * shrink;
  placed.height = textHeight * shrink;
  float x = label.at.x;
  if (label.align == LabelAlign::Centre) {
    x -= placed.width * 0.5f;
  } else if (label.align == LabelAlign::Right) {
    x -= placed.width;
  }
  placed.topLeft = {std::clamp(x, kLabelPadX, std::max(kLabelPadX, viewSize.x - placed.width - kLabelPadX)),
                    std::clamp(label.at.y, kLabelPadY, std::max(kLabelPadY, viewSize.y - placed.height - kLabelPadY))};
  return placed;
}

LabelBox labelBox(const LabelPlacement& placed) {
  return {placed.topLeft - glm::vec2(kLabelPadX, kLabelPadY),
          placed.topLeft + glm::vec2(placed.width + kLabelPadX, placed.height + kLabelPadY)};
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
  // Centred labels on one row (a sweep's spheres side by side) each get the
  // room to their nearest neighbour, so a narrow view shrinks them instead
  // of running them together.
  const float row = 0.05f * static_cast<float>(viewport.height);
  const float gap = 2.0f * kLabelPadX + 4.0f;
  for (ViewLabel& a : labels) {
    for (const ViewLabel& b : labels) {
      if (&a != &b && std::abs(a.at.y - b.at.y) < row) {
        const float room = std::max(1.0f, std::abs(a.at.x - b.at.x) - gap);
        a.maxWidth = a.maxWidth > 0.0f ? std::min(a.maxWidth, room) : room;
      }
    }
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
                      kWhite, LabelAlign::Left,
                      std::max(1.0f, static_cast<float>(viewport.width) - textHeight * 0.5f - 2.0f * kLabelPadX)});
  }
  return labels;
}

std::vector<ViewLabel> splitCaptions(const std::string& left, const std::string& right, float divider,
                                     Viewport viewport, float textHeight) {
  const auto width = static_cast<float>(viewport.width);
  const float x = std::clamp(divider, 0.0f, 1.0f) * width;
  const float y = textHeight * (0.6f / 1.4f);
  // The captions' text ends kGap from the divider, their boxes kLabelPadX
  // further out; on the outer side their boxes stay kLabelPadX inside the
  // view (the view's edge is where placeLabel's clamp would put them).
  constexpr float kGap = 12.0f;
  const float leftRoom = x - kGap - 2.0f * kLabelPadX;
  const float rightRoom = width - x - kGap - 2.0f * kLabelPadX;
  std::vector<ViewLabel> captions;
  if (leftRoom >= 2.0f * textHeight) {
    captions.push_back({glm::vec2(x - kGap, y), left, kWhite, LabelAlign::Right, leftRoom});
  }
  if (rightRoom >= 2.0f * textHeight) {
    captions.push_back({glm::vec2(x + kGap, y), right, kWhite, LabelAlign::Left, rightRoom});
  }
  return captions;
}

}  // namespace lightlab
