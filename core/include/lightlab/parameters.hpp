#pragma once

#include <string_view>

namespace lightlab {

/// A scalar parameter's valid range and default, as data: the same table
/// validates scene files, bounds the viewer's sliders and drives the tests.
struct ParameterRange {
  std::string_view name;
  float min;
  float max;
  float defaultValue;
  bool logarithmic;  ///< the slider should move in log space
};

namespace parameters {
inline constexpr ParameterRange kShininess{"shininess", 0.0f, 10000.0f, 32.0f, true};
inline constexpr ParameterRange kReflectance{"reflectance", 0.0f, 1.0f, 0.8f, false};
inline constexpr ParameterRange kFovyDeg{"fovy_deg", 1.0f, 179.0f, 30.0f, false};
inline constexpr ParameterRange kAngleDeg{"angle_deg", -360.0f, 360.0f, 0.0f, false};
/// Light intensities are ≥ 0 with no upper bound in files; sliders stop at max.
inline constexpr ParameterRange kLightIntensity{"intensity", 0.0f, 4.0f, 1.0f, false};
inline constexpr ParameterRange kAttenuation{"attenuation", 0.0f, 2.0f, 0.0f, false};

/// Shininess values the lecture talks about, marked on the slider:
/// below 100 broad highlights, 100 to 500 metals.
inline constexpr float kBroadHighlightBelow = 100.0f;
inline constexpr float kMetalsFrom = 100.0f;
inline constexpr float kMetalsTo = 500.0f;
}  // namespace parameters

/// Slider mapping for logarithmic ranges that include 0: the slider position
/// u in [0,1] maps to (1+max)^u − 1, so 0 stays reachable and 1..max spreads evenly.
float logSliderToValue(const ParameterRange& range, float u);
float valueToLogSlider(const ParameterRange& range, float value);

}  // namespace lightlab
