#include "lightlab/exponent_match.hpp"

#include <cmath>

namespace lightlab {

double phongHalfIntensityAngle(double phongExponent) {
  return std::acos(std::pow(2.0, -1.0 / phongExponent));
}

double matchedBlinnPhongExponent(double phongExponent) {
  if (!(phongExponent > 0.0)) {
    return 0.0;
  }
  const double phi0 = phongHalfIntensityAngle(phongExponent);
  // For very large e, cos(phi0/2) rounds towards 1 and log() loses digits;
  // log1p of (cos − 1) = −2 sin²(phi0/4) keeps them.
  const double s = std::sin(phi0 / 4.0);
  return std::log(0.5) / std::log1p(-2.0 * s * s);
}

}  // namespace lightlab
