#include "lightlab/animation.hpp"

#include "lightlab/orbit.hpp"
#include "number_text.hpp"

#include <cerrno>
#include <charconv>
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

std::optional<OrbitSpec> parseOrbitSpec(std::string_view text) {
  if (text == "camera") {
    return OrbitSpec{true, 0};
  }
  if (text.starts_with("light:")) {
    const char* first = text.data() + 6;
    const char* last = text.data() + text.size();
    int k = -1;
    const auto [ptr, ec] = std::from_chars(first, last, k);
    if (ec == std::errc() && ptr == last && first != last && k >= 0) {
      return OrbitSpec{false, k};
    }
  }
  return std::nullopt;
}

namespace {

std::string vectorText(const glm::vec3& v) {
  std::string out = "[";
  for (int i = 0; i < 3; ++i) {
    out += (i ? "," : "") + number_text::shortest(number_text::shortestAsDouble(v[i]));
  }
  return out + "]";
}

}  // namespace

std::vector<SceneOverride> animationFrameOverrides(const AnimationPlan& plan, const Scene& scene,
                                                   const glm::vec3& centre, int frame) {
  std::vector<SceneOverride> out;
  for (const AnimatedParameter& p : plan.parameters) {
    out.push_back({p.keyPath, number_text::shortest(animatedValue(p, frame, plan.frames))});
  }
  const float angle = orbitAngle(frame, plan.frames);
  const glm::vec3 vertical{0.0f, 1.0f, 0.0f};
  for (const OrbitSpec& o : plan.orbits) {
    if (o.camera) {
      out.push_back(
          {"camera.eye", vectorText(orbitAbout(scene.camera.eye, scene.camera.target, scene.camera.up, angle))});
      continue;
    }
    if (o.light < 0 || o.light >= static_cast<int>(scene.lights.size())) {
      continue;
    }
    const Light& light = scene.lights[static_cast<std::size_t>(o.light)];
    const std::string key = "lights[" + std::to_string(o.light) + "].";
    if (light.type == LightType::Point) {
      out.push_back({key + "position", vectorText(orbitAbout(light.position, centre, vertical, angle))});
    } else {
      out.push_back({key + "direction", vectorText(orbitAbout(light.direction, glm::vec3(0.0f), vertical, angle))});
    }
  }
  return out;
}

std::optional<int> orbitLightMissing(const AnimationPlan& plan, const Scene& scene) {
  for (const OrbitSpec& o : plan.orbits) {
    if (!o.camera && (o.light < 0 || o.light >= static_cast<int>(scene.lights.size()))) {
      return o.light;
    }
  }
  return std::nullopt;
}

}  // namespace lightlab
