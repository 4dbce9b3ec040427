#include "lightlab/builtin_challenges.hpp"

#include "lightlab/exponent_match.hpp"
#include "lightlab/translation.hpp"

#include "number_text.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace lightlab {

namespace {

// Each challenge is written in the lesson format itself (a lesson of one
// step), so it is read by the same rules as a lecturer's file.
std::string oneStep(std::string_view title, std::string_view step) {
  return R"({"version": 1, "title": ")" + std::string(title) + R"(", "steps": [)" + std::string(step) + "]}";
}

constexpr std::string_view kShininess = R"json({
  "kind": "challenge",
  "title": "Find α",
  "scene": "builtin:default",
  "notes": "The target is the same sphere with another shininess α. Move α until your highlight is the target's: the larger α, the smaller and sharper the highlight.",
  "challenge": {
    "parameters": [
      {"path": "objects[0].material.shininess", "label": "α (shininess)", "hidden": 90, "range": [1, 500], "log": true}
    ]
  }
})json";

constexpr std::string_view kLightPosition = R"json({
  "kind": "challenge",
  "title": "Find the light's position",
  "scene": "builtin:default",
  "notes": "The point light has moved. Find where it is: the highlight sits where the reflected light points at the eye, and the lit side faces the light.",
  "challenge": {
    "parameters": [
      {"path": "lights[0].position", "label": "light position (x, y, z)", "hidden": [-2, 1, 3], "range": [-5, 5], "log": false}
    ]
  }
})json";

constexpr std::string_view kAttenuation = R"json({
  "kind": "challenge",
  "title": "Find a, b, c",
  "scene": "builtin:default",
  "set": [
    "objects[0].mesh=\"plane\"",
    "objects[0].transforms=[{\"scale\":[4,1,4]}]",
    "lights[0].position=[0,1,0]",
    "camera.eye=[0,6,8]"
  ],
  "notes": "A point light 1 above a plane, attenuated by 1/(a + b·d + c·d²). Find a, b and c: a dims everything alike, b and c make the light fall off with the distance d (c faster).",
  "challenge": {
    "parameters": [
      {"path": "lights[0].attenuation", "label": "attenuation a, b, c", "hidden": [1, 0.35, 0.44], "range": [0, 2], "log": false}
    ]
  }
})json";

// The answer is e'(α) (core/exponent_match) to a tenth: the Blinn-Phong exponent whose
// highlight has Phong's half-intensity angle. The target is Phong, so no
// exponent matches every pixel; "Matched!" is as close as e' gets.
std::string blinnPhongExponent() {
  const double alpha = 32.0;
  // To the slider's tenths (its "%.1f"), so that dragging can reach it.
  const std::string answer = number_text::shortest(std::round(matchedBlinnPhongExponent(alpha) * 10.0) / 10.0);
  return R"json({
  "kind": "challenge",
  "title": "Match a Phong highlight with Blinn-Phong",
  "scene": "builtin:default",
  "set": ["lighting.model=\"blinn-phong\"", "lights[0].position=[0,4,5]"],
  "notes": "The target is Phong with α = 32; yours is Blinn-Phong. The same exponent gives Blinn-Phong a larger highlight (the angle between n and h is about half the angle between r and v): find the exponent e that makes it as small as Phong's.",
  "challenge": {
    "parameters": [
      {"path": "objects[0].material.shininess", "label": "e (Blinn-Phong exponent)", "hidden": )json" +
         answer + R"json(, "range": [1, 1000], "log": true}
    ],
    "target_set": ["lighting.model=\"phong\"", "objects[0].material.shininess=32"]
  }
})json";
}

std::vector<BuiltinChallenge> makeBuiltins() {
  struct Text {
    std::string_view id;
    std::string_view title;
    std::string step;
  };
  const Text texts[] = {
      // The menu's titles (their JSON's are the step's).
      {"challenge-shininess", i18n::trNoop("Find α"), std::string(kShininess)},
      {"challenge-light-position", i18n::trNoop("Find the light's position"), std::string(kLightPosition)},
      {"challenge-attenuation", i18n::trNoop("Find a, b, c (attenuation)"), std::string(kAttenuation)},
      {"challenge-blinn-phong-exponent", i18n::trNoop("Match a Phong highlight with Blinn-Phong"),
       blinnPhongExponent()},
  };
  std::vector<BuiltinChallenge> out;
  for (const Text& t : texts) {
    const std::string source = "builtin:" + std::string(t.id);
    LessonParseResult parsed = parseLesson(oneStep(t.title, t.step), source, {});
    if (!parsed.ok()) {
      // A bug in the texts above, caught by tests/core/challenge_test.cpp.
      throw std::logic_error(source + ": " + parsed.describe());
    }
    out.push_back({t.id, t.title, std::move(*parsed.lesson)});
  }
  return out;
}

}  // namespace

const std::vector<BuiltinChallenge>& builtinChallenges() {
  static const std::vector<BuiltinChallenge> challenges = makeBuiltins();
  return challenges;
}

std::optional<Lesson> findBuiltinChallenge(std::string_view id) {
  for (const BuiltinChallenge& b : builtinChallenges()) {
    if (b.id == id) {
      return b.lesson;
    }
  }
  return std::nullopt;
}

}  // namespace lightlab
