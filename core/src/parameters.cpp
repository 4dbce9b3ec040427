#include "lightlab/parameters.hpp"

#include <algorithm>
#include <cmath>

namespace lightlab {

float logSliderToValue(const ParameterRange& range, float u) {
  u = std::clamp(u, 0.0f, 1.0f);
  const float span = range.max - range.min;
  return range.min + std::pow(1.0f + span, u) - 1.0f;
}

float valueToLogSlider(const ParameterRange& range, float value) {
  const float span = range.max - range.min;
  const float offset = std::clamp(value - range.min, 0.0f, span);
  return std::log1p(offset) / std::log1p(span);
}

}  // namespace lightlab
