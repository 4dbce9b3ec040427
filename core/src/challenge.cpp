#include "lightlab/challenge.hpp"

#include "lightlab/parameters.hpp"

#include "number_text.hpp"

#include <nlohmann/json.hpp>

#include <charconv>
#include <cmath>

namespace lightlab {

namespace {

using json = nlohmann::ordered_json;

// Walks "objects[0].material.shininess" through the scene's JSON; null
// when a key or index is missing.
const json* walk(const json& root, std::string_view path) {
  const json* node = &root;
  while (!path.empty()) {
    if (path.front() == '[') {
      const std::size_t close = path.find(']');
      std::size_t i = 0;
      if (close == std::string_view::npos) {
        return nullptr;
      }
      const auto [ptr, ec] = std::from_chars(path.data() + 1, path.data() + close, i);
      if (ec != std::errc() || ptr != path.data() + close || !node->is_array() || i >= node->size()) {
        return nullptr;
      }
      node = &(*node)[i];
      path.remove_prefix(close + 1);
    } else {
      const std::size_t end = path.find_first_of(".[");
      const std::string key(path.substr(0, end));
      if (key.empty() || !node->is_object() || !node->contains(key)) {
        return nullptr;
      }
      node = &(*node)[key];
      path.remove_prefix(end == std::string_view::npos ? path.size() : end);
    }
    if (!path.empty() && path.front() == '.') {
      path.remove_prefix(1);
      if (path.empty()) {
        return nullptr;  // "material." names nothing
      }
    }
  }
  return node;
}

SceneParseResult withOverrides(const Scene& scene, const std::vector<SceneOverride>& overrides) {
  return parseScene(sceneToJson(scene, JsonLayout::Compact), "the challenge", overrides);
}

std::vector<SceneOverride> hiddenOverrides(const Challenge& challenge) {
  std::vector<SceneOverride> out;
  for (const ChallengeParameter& p : challenge.parameters) {
    out.push_back(parameterOverride(p.keyPath, p.components, p.hidden));
  }
  return out;
}

}  // namespace

std::optional<ParameterValue> readParameter(const Scene& scene, std::string_view keyPath, std::string* whyNot) {
  const json root = json::parse(sceneToJson(scene, JsonLayout::Compact));
  const json* node = walk(root, keyPath);
  auto fail = [whyNot](std::string why) -> std::optional<ParameterValue> {
    if (whyNot) {
      *whyNot = std::move(why);
    }
    return std::nullopt;
  };
  if (!node) {
    return fail("names nothing in the step's scene (a key path as for --set, e.g. objects[0].material.shininess)");
  }
  ParameterValue v;
  if (node->is_number()) {
    v.value.x = node->get<float>();
    return v;
  }
  if (node->is_array() && node->size() == 3) {
    for (std::size_t i = 0; i < 3; ++i) {
      if (!(*node)[i].is_number()) {
        return fail("is not a number or a vector of 3 numbers");
      }
      v.value[static_cast<int>(i)] = (*node)[i].get<float>();
    }
    v.components = 3;
    return v;
  }
  return fail("is " + std::string(node->is_string() ? "a string (" + node->dump() + ")" : node->type_name()) +
              ", not a number or a vector of 3 numbers");
}

std::optional<ParameterSlider> defaultSlider(std::string_view keyPath) {
  const std::size_t dot = keyPath.find_last_of('.');
  const std::string_view key = dot == std::string_view::npos ? keyPath : keyPath.substr(dot + 1);
  const auto from = [](const ParameterRange& r) { return ParameterSlider{r.min, r.max, r.logarithmic}; };
  if (key == "shininess") {
    return from(parameters::kShininess);
  }
  if (key == "ka" || key == "kd" || key == "ks") {
    return from(parameters::kReflectance);
  }
  if (key == "background") {
    return from(parameters::kBackground);
  }
  if (key == "ambient" || key == "diffuse" || key == "specular") {
    return from(parameters::kLightIntensity);
  }
  if (key == "attenuation") {
    return from(parameters::kAttenuation);
  }
  if (key == "fovy_deg") {
    return from(parameters::kFovyDeg);
  }
  if (key == "angle_deg") {
    return from(parameters::kAngleDeg);
  }
  return std::nullopt;
}

SceneOverride parameterOverride(std::string_view keyPath, int components, glm::vec3 value) {
  std::string text;
  if (components == 1) {
    text = number_text::shortest(number_text::shortestAsDouble(value.x));
  } else {
    text = "[";
    for (int i = 0; i < 3; ++i) {
      text += (i ? "," : "") + number_text::shortest(number_text::shortestAsDouble(value[i]));
    }
    text += "]";
  }
  return SceneOverride{std::string(keyPath), text};
}

SceneParseResult challengeAnswer(const Scene& scene, const Challenge& challenge) {
  return withOverrides(scene, hiddenOverrides(challenge));
}

SceneParseResult challengeTarget(const Scene& scene, const Challenge& challenge) {
  std::vector<SceneOverride> overrides = hiddenOverrides(challenge);
  overrides.insert(overrides.end(), challenge.targetSet.begin(), challenge.targetSet.end());
  return withOverrides(scene, overrides);
}

}  // namespace lightlab
