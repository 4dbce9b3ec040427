#pragma once

#include <glm/vec3.hpp>

namespace lightlab {

/// The angle of frame `frame` of an orbit that goes once around in
/// `frameCount` frames: 2π·frame/frameCount radians, so frame 0 is the scene
/// as written and the last frame stops one step short of it (the animation
/// loops without a repeated frame).
float orbitAngle(int frame, int frameCount);

/// `point` turned by `angle` radians about the line through `centre` along
/// `axis` (right-handed: positive angles turn counter-clockwise seen from
/// the tip of `axis`). The distance to the line and the height along it
/// stay as they were. `axis` need not be unit length but must not be zero;
/// a zero axis returns `point` unchanged.
glm::vec3 orbitAbout(const glm::vec3& point, const glm::vec3& centre, const glm::vec3& axis, float angle);

}  // namespace lightlab
