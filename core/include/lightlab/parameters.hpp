#pragma once

#include <array>
#include <limits>
#include <string_view>

namespace lightlab {

/// What a scene file may hold for a parameter, beside the slider's [min, max].
enum class FileLimit {
  Range,       ///< exactly [min, max], the slider's range
  AtLeastMin,  ///< ≥ min with no upper bound: the slider stops at max, a file need not
  AnyFinite,   ///< any finite number (a rotation of 720° is a rotation too)
};

/// A scalar parameter's valid range and default, as data: the same table
/// validates scene files (core/src/scene_json.cpp reads fileMin/fileMax),
/// bounds the viewer's sliders and drives the tests (tests/core/parameters_test.cpp).
struct ParameterRange {
  std::string_view name;
  float min;  ///< the slider's range, and the file's unless `inFiles` widens it
  float max;
  float defaultValue;
  bool logarithmic;  ///< the slider should move in log space
  FileLimit inFiles = FileLimit::Range;

  /// The least and greatest values a scene file may hold (±infinity where unbounded).
  constexpr double fileMin() const {
    return inFiles == FileLimit::AnyFinite ? -std::numeric_limits<double>::infinity() : static_cast<double>(min);
  }
  constexpr double fileMax() const {
    return inFiles == FileLimit::Range ? static_cast<double>(max) : std::numeric_limits<double>::infinity();
  }
};

namespace parameters {
inline constexpr ParameterRange kShininess{"shininess", 0.0f, 10000.0f, 32.0f, true};
/// k_a, k_d, k_s: each component a fraction of the light reflected.
inline constexpr ParameterRange kReflectance{"reflectance", 0.0f, 1.0f, 0.8f, false};
/// The colour of pixels no object covers.
inline constexpr ParameterRange kBackground{"background", 0.0f, 1.0f, 0.0f, false};
/// [1°, 179°], in files as on the slider: a perspective needs 0 < fovy < 180°, and
/// near those ends tan(fovy/2) makes the projection degenerate (a float rounds
/// 179.99999 up to 180); nothing a lecture shows needs a wider or narrower lens.
inline constexpr ParameterRange kFovyDeg{"fovy_deg", 1.0f, 179.0f, 30.0f, false};
/// A rotation's angle: the slider turns one full turn either way; files may say 720.
inline constexpr ParameterRange kAngleDeg{"angle_deg", -360.0f, 360.0f, 0.0f, false, FileLimit::AnyFinite};
/// Light intensities are ≥ 0 with no upper bound in files; sliders stop at max.
inline constexpr ParameterRange kLightIntensity{"intensity", 0.0f, 4.0f, 1.0f, false, FileLimit::AtLeastMin};
/// Each of a, b, c in 1/(a + b·d + c·d²); ≥ 0 with no upper bound in files.
inline constexpr ParameterRange kAttenuation{"attenuation", 0.0f, 2.0f, 0.0f, false, FileLimit::AtLeastMin};

/// Every row above, for code and tests that walk the whole table.
inline constexpr std::array kAll{kShininess, kReflectance,    kBackground, kFovyDeg,
                                 kAngleDeg,  kLightIntensity, kAttenuation};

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
