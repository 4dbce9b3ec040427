#pragma once

#include "lightlab/parameters.hpp"

namespace lightlab::ui_ranges {

// Slider ranges the core's parameter table (lightlab/parameters.hpp) does not
// define, kept as data in one place so no panel holds a magic number. Files
// may hold values beyond a slider's range (keyboard focus + Enter types them
// in); `inFiles` says how far a typed value may go: anywhere for positions,
// offsets, axes and scales (the panels and the validator have their own rules
// for zero), while near and far stay within the slider (0 is no perspective).

/// α on the Material panel: logarithmic from 1 to the contract's maximum.
inline constexpr ParameterRange kShininessSlider{parameters::kShininess.name, 1.0f, parameters::kShininess.max,
                                                 parameters::kShininess.defaultValue, true};
inline constexpr ParameterRange kTranslate{"translate", -5.0f, 5.0f, 0.0f, false, FileLimit::AnyFinite};
/// Never 0: the contract forbids a zero scale (M would be singular).
inline constexpr ParameterRange kScale{"scale", 0.05f, 4.0f, 1.0f, false, FileLimit::AnyFinite};
inline constexpr ParameterRange kAxis{"axis", -1.0f, 1.0f, 0.0f, false, FileLimit::AnyFinite};
inline constexpr ParameterRange kLightPosition{"position", -20.0f, 20.0f, 0.0f, false, FileLimit::AnyFinite};
inline constexpr ParameterRange kLightDirection{"direction", -5.0f, 5.0f, 0.0f, false, FileLimit::AnyFinite};
inline constexpr ParameterRange kCameraPosition{"eye", -50.0f, 50.0f, 0.0f, false, FileLimit::AnyFinite};
inline constexpr ParameterRange kNearPlane{"near", 0.01f, 50.0f, 1.0f, true};
inline constexpr ParameterRange kFarPlane{"far", 1.0f, 2000.0f, 100.0f, true};

/// Screenshots rendered offscreen at a chosen size: up to 8K UHD.
inline constexpr int kMaxScreenshotWidth = 7680;
inline constexpr int kMaxScreenshotHeight = 4320;

}  // namespace lightlab::ui_ranges
