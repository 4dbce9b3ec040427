#pragma once

#include "lightlab/camera.hpp"

#include <glm/vec2.hpp>

/// Mouse camera moves on a core Camera, as the viewer's 3D view applies
/// them. Pure functions: no window, no GL.
namespace lightlab::camera_control {

/// Turns the eye about the target: `deltaPixels` of mouse motion; a drag
/// across the view's height turns by about 180°. The eye keeps its
/// distance and never passes over the poles of `up` (the view would flip).
Camera orbit(const Camera& camera, glm::vec2 deltaPixels, const Viewport& viewport);

/// The keyboard's orbit: the same turn as a mouse drag, in degrees
/// (positive yaw turns the object right, positive pitch tilts it down).
Camera orbitByDegrees(const Camera& camera, float yawDeg, float pitchDeg);

/// Moves eye and target together in the view plane so that the point under
/// the target follows the mouse.
Camera pan(const Camera& camera, glm::vec2 deltaPixels, const Viewport& viewport);

/// Moves the eye towards (wheel > 0) or away from the target, by 10% per
/// wheel step; never onto the target.
Camera zoom(const Camera& camera, float wheelSteps);

}  // namespace lightlab::camera_control
