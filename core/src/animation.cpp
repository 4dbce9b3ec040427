#include "lightlab/animation.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <string>

namespace lightlab {

namespace {

const char* const kExpected =
    "expected KEY=FROM..TO or KEY=FROM..TO:log, e.g. objects[0].material.shininess=1..1000:log";

// A whole-text number: strtod must consume all of it and give a finite value.
std::optional<double> parseNumber(std::string_view text) {
  if (text.empty() || text.front() == ' ' || text.back() == ' ') {
    return std::nullopt;
  }
  const std::string copy(text);
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(copy.c_str(), &end);
  if (end != copy.c_str() + copy.size() || errno == ERANGE || !std::isfinite(v)) {
    return std::nullopt;
  }
  return v;
}

}  // namespace

std::variant<AnimatedParameter, AnimateSpecError> parseAnimateSpec(std::string_view text) {
  const std::size_t eq = text.find('=');
  if (eq == std::string_view::npos || eq == 0) {
    return AnimateSpecError{"", kExpected};
  }
  AnimatedParameter p;
  p.keyPath = std::string(text.substr(0, eq));
  std::string_view range = text.substr(eq + 1);
  if (range.ends_with(":log")) {
    p.steps = AnimationSteps::Logarithmic;
    range.remove_suffix(4);
  }
  const std::size_t dots = range.find("..");
  if (dots == std::string_view::npos) {
    return AnimateSpecError{p.keyPath, kExpected};
  }
  const auto from = parseNumber(range.substr(0, dots));
  const auto to = parseNumber(range.substr(dots + 2));
  if (!from || !to) {
    return AnimateSpecError{p.keyPath,
                            std::string("'") + std::string(range) + "': FROM and TO must be numbers; " + kExpected};
  }
  p.from = *from;
  p.to = *to;
  if (p.steps == AnimationSteps::Logarithmic && (p.from <= 0.0 || p.to <= 0.0)) {
    return AnimateSpecError{p.keyPath, ":log needs FROM and TO greater than 0 (got " + std::string(range) + ")", true};
  }
  return p;
}

double animatedValue(const AnimatedParameter& p, int frame, int frameCount) {
  if (frameCount <= 1 || frame <= 0) {
    return p.from;
  }
  if (frame >= frameCount - 1) {
    return p.to;
  }
  const double t = static_cast<double>(frame) / static_cast<double>(frameCount - 1);
  if (p.steps == AnimationSteps::Logarithmic) {
    return p.from * std::pow(p.to / p.from, t);
  }
  return p.from + (p.to - p.from) * t;
}

}  // namespace lightlab
