#pragma once

#include "lightlab/camera.hpp"
#include "lightlab/light.hpp"

#include <glm/vec2.hpp>

#include <optional>
#include <span>

namespace lightlab {

/// The light whose marker is under window point `windowPos` (pixels of the
/// 3D view, y down), the nearest to the eye when several overlap. A marker
/// is hit within its drawn radius or `minPickRadiusPx`, whichever is larger,
/// so small markers stay easy to grab.
std::optional<int> pickLightMarker(std::span<const Light> lights, const Camera& camera, const Viewport& viewport,
                                   glm::vec2 windowPos, float minPickRadiusPx);

/// Moves light `light` so that its marker follows the mouse to `windowPos`,
/// staying at the window depth `depth01` it had when the drag began: a point
/// light's position moves in the plane parallel to the view; a directional
/// light's direction turns towards the marker's new place (length kept).
Light dragLightMarker(const Light& light, const Camera& camera, const Viewport& viewport, glm::vec2 windowPos,
                      float depth01);

/// The window depth of a light's marker, for dragLightMarker.
float lightMarkerDepth(const Light& light, const Camera& camera, const Viewport& viewport);

}  // namespace lightlab
