#pragma once

// The text over the 3D view: each object's exponent (the shininess sweep),
// the probe's arrow names and angles, the split view's captions. Laid out in
// the view's own pixels (y down) from plain data, so the viewer draws them
// with ImGui and screenshots and `lightlab render --labels` paint the same
// text at the same places (labels/label_painter.hpp). No GL, no ImGui.

#include "lightlab/camera.hpp"
#include "lightlab/scene.hpp"
#include "render/probe_reading.hpp"

#include <glm/vec2.hpp>

#include <cstddef>
#include <span>
#include <string>
#include <vector>

namespace lightlab {

enum class LabelAlign { Left, Centre, Right };

struct ViewLabel {
  glm::vec2 at{0.0f};                 ///< top of the text; its left end, centre or right end as `align` says
  std::string text;                   ///< UTF-8
  unsigned int colour = 0xFFFFFFFFu;  ///< RGBA as 0xAABBGGRR (ImGui's IM_COL32)
  LabelAlign align = LabelAlign::Left;
  /// The widest the text may be, box padding not included; 0: no limit but
  /// the view's. Wider text is drawn smaller (placeLabel), so labels laid
  /// out side by side never run into each other.
  float maxWidth = 0.0f;
};

/// The dark box behind each label's text: this much larger than the text on
/// each side, rounded, and this opaque.
inline constexpr float kLabelPadX = 3.0f;
inline constexpr float kLabelPadY = 1.0f;
inline constexpr float kLabelRounding = 3.0f;
inline constexpr unsigned int kLabelBoxAlpha = 150;  ///< of 255

/// Where a label's text goes and how large, box padding not included.
struct LabelPlacement {
  glm::vec2 topLeft{0.0f};
  float width = 0.0f;   ///< of the text as drawn
  float height = 0.0f;  ///< the text height to draw it at (≤ the one asked for)
};

/// A label whose text is `textWidth` wide at `textHeight`: drawn smaller when
/// that is wider than its maxWidth or than the view (less its box), aligned
/// as it asks, then moved inside the view with its box. The viewer and the
/// painter both place labels by this.
LabelPlacement placeLabel(const ViewLabel& label, float textWidth, float textHeight, glm::vec2 viewSize);

/// The placed label's box (text and padding) as min and max corners.
struct LabelBox {
  glm::vec2 min{0.0f};
  glm::vec2 max{0.0f};
};
LabelBox labelBox(const LabelPlacement& placed);

/// The label height for an image of `height` pixels when nothing else says:
/// the viewer's at a 720-pixel-high view, in proportion elsewhere.
float defaultLabelHeight(int height);

/// "α = …" (Phong) or "e = …" (Blinn-Phong) centred under each object.
/// `matchedFrom`, when not empty, holds the Phong α each Blinn-Phong
/// exponent was matched from ("e' = … (α …)"). Objects behind the camera
/// get none.
std::vector<ViewLabel> exponentLabels(const Scene& scene, const Camera& camera, Viewport viewport,
                                      std::span<const float> matchedFrom = {});

/// The probe's arrow names at their tips and its angles for `light` in the
/// view's bottom-left corner. `arrowLength` as the arrows are drawn
/// (probeArrowLength).
std::vector<ViewLabel> probeLabels(const ProbeReading& reading, std::size_t light, float arrowLength,
                                   const Camera& camera, Viewport viewport, float textHeight);

/// The split view's two captions either side of the divider at `divider`
/// (0…1 of the width), near the top. Each is kept to its own half (its
/// maxWidth is the room between the divider and the view's edge), so at any
/// view width and text height they shrink before they touch; a half too
/// narrow to read anything in (under two text heights) gets no caption.
std::vector<ViewLabel> splitCaptions(const std::string& left, const std::string& right, float divider,
                                     Viewport viewport, float textHeight);

}  // namespace lightlab
