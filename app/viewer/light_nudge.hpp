#pragma once

#include "lightlab/camera.hpp"
#include "lightlab/light.hpp"

namespace lightlab {

/// One press of an arrow key on a light, as seen from `camera`: the
/// keyboard's way to do what dragging its marker does (WCAG 2.5.7).
enum class LightNudge { Left, Right, Up, Down, Nearer, Farther };

/// A point light moves a twentieth of the camera's distance to its target
/// along the view's right, up or forward axis, so a press is the same step
/// on screen whatever the scene's size. A directional light turns 5° about
/// the view's up or right axis (its length kept); Nearer and Farther leave
/// it as it is, since a direction has no distance.
Light nudgeLight(const Light& light, const Camera& camera, LightNudge nudge);

}  // namespace lightlab
