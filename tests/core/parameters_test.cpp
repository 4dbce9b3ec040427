#include "lightlab/parameters.hpp"

#include "lightlab/scene_json.hpp"

#include <gtest/gtest.h>

#include <charconv>
#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

namespace lightlab {
namespace {

// A valid scene with every key the table's rows bound: a rotation (angle_deg)
// and a point light (intensities, attenuation).
constexpr std::string_view kBase = R"({
  "objects": [{"mesh": "cube", "transforms": [{"rotate": {"angle_deg": 10, "axis": [0, 0, 1]}}]}],
  "lights": [{"type": "point", "position": [0, 3, 4], "attenuation": [1, 0, 0]}]
})";

// Where a row's value goes in a scene file, and where it lands in the Scene.
struct Place {
  std::string keyPath;
  std::function<float(const Scene&)> read;
};

std::vector<Place> placesOf(std::string_view row) {
  if (row == "shininess") {
    return {{"objects[0].material.shininess", [](const Scene& s) { return s.objects[0].material.shininess; }}};
  }
  if (row == "reflectance") {
    return {{"objects[0].material.ka", [](const Scene& s) { return s.objects[0].material.ka.y; }},
            {"objects[0].material.kd", [](const Scene& s) { return s.objects[0].material.kd.y; }},
            {"objects[0].material.ks", [](const Scene& s) { return s.objects[0].material.ks.y; }}};
  }
  if (row == "background") {
    return {{"background", [](const Scene& s) { return s.background.z; }}};
  }
  if (row == "fovy_deg") {
    return {{"camera.fovy_deg", [](const Scene& s) { return s.camera.fovyDeg; }}};
  }
  if (row == "angle_deg") {
    return {{"objects[0].transforms[0].rotate.angle_deg",
             [](const Scene& s) { return std::get<Rotate>(s.objects[0].transforms[0]).angleDeg; }}};
  }
  if (row == "intensity") {
    return {{"lights[0].ambient", [](const Scene& s) { return s.lights[0].ambient.x; }},
            {"lights[0].diffuse", [](const Scene& s) { return s.lights[0].diffuse.x; }},
            {"lights[0].specular", [](const Scene& s) { return s.lights[0].specular.x; }}};
  }
  if (row == "attenuation") {
    // b and c: with a = 1 kept, a zero b or c is no all-zero attenuation.
    return {{"lights[0].attenuation[1]", [](const Scene& s) { return s.lights[0].attenuation.y; }},
            {"lights[0].attenuation[2]", [](const Scene& s) { return s.lights[0].attenuation.z; }}};
  }
  return {};
}

// Shortest text that reads back as exactly `v` (so nextafter survives JSON).
std::string json(double v) {
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, res.ptr);
}

SceneParseResult parseWith(const Place& place, double value) {
  return parseScene(kBase, "table.json", {SceneOverride{place.keyPath, json(value)}});
}

::testing::AssertionResult accepts(const Place& place, double value) {
  const SceneParseResult r = parseWith(place, value);
  if (!r.ok()) {
    return ::testing::AssertionFailure() << place.keyPath << " = " << json(value) << " rejected: " << r.describe();
  }
  if (place.read(*r.scene) != static_cast<float>(value)) {
    return ::testing::AssertionFailure() << place.keyPath << " = " << json(value) << " read back as "
                                         << place.read(*r.scene);
  }
  return ::testing::AssertionSuccess();
}

::testing::AssertionResult rejects(const Place& place, double value) {
  const SceneParseResult r = parseWith(place, value);
  if (r.ok()) {
    return ::testing::AssertionFailure() << place.keyPath << " = " << json(value) << " accepted";
  }
  if (r.errors.size() != 1 || r.errors[0].keyPath.rfind(place.keyPath, 0) != 0) {
    return ::testing::AssertionFailure() << place.keyPath << " = " << json(value)
                                         << " rejected, but not (only) there: " << r.describe();
  }
  return ::testing::AssertionSuccess();
}

TEST(ParameterTable, EveryRowHasAKeyInThisTest) {
  for (const ParameterRange& row : parameters::kAll) {
    EXPECT_FALSE(placesOf(row.name).empty()) << "row '" << row.name << "': add where it goes in a scene file";
  }
}

TEST(ParameterTable, DefaultsLieWithinTheSliderRange) {
  for (const ParameterRange& row : parameters::kAll) {
    EXPECT_LT(row.min, row.max) << row.name;
    EXPECT_GE(row.defaultValue, row.min) << row.name;
    EXPECT_LE(row.defaultValue, row.max) << row.name;
  }
}

// The validator reads the table: each row's file limits are exactly what a
// scene file may hold, and the smallest step past one is an error.
TEST(ParameterTable, SceneFilesAcceptEachRowsLimitsAndRejectJustOutside) {
  constexpr double kInfinity = std::numeric_limits<double>::infinity();
  for (const ParameterRange& row : parameters::kAll) {
    SCOPED_TRACE(std::string(row.name));
    for (const Place& place : placesOf(row.name)) {
      EXPECT_TRUE(accepts(place, row.min));
      EXPECT_TRUE(accepts(place, row.max));
      EXPECT_TRUE(accepts(place, row.defaultValue));
      if (std::isfinite(row.fileMin())) {
        EXPECT_TRUE(accepts(place, row.fileMin()));
        EXPECT_TRUE(rejects(place, std::nextafter(row.fileMin(), -kInfinity)));
      } else {
        EXPECT_TRUE(accepts(place, -1e30));
      }
      if (std::isfinite(row.fileMax())) {
        EXPECT_TRUE(accepts(place, row.fileMax()));
        EXPECT_TRUE(rejects(place, std::nextafter(row.fileMax(), kInfinity)));
      } else {
        EXPECT_TRUE(accepts(place, 1e30));
      }
    }
  }
}

// Files hold what the fovy slider offers, no more: 0.5° and 179.5° were
// accepted while the table said [1, 179].
TEST(ParameterTable, FieldOfViewInFilesIsOneTo179Degrees) {
  for (const char* value : {"0.5", "179.5"}) {
    const SceneParseResult r = parseScene(kBase, "table.json", {SceneOverride{"camera.fovy_deg", value}});
    ASSERT_EQ(r.errors.size(), 1u) << value;
    EXPECT_EQ(r.errors[0].keyPath, "camera.fovy_deg");
    EXPECT_NE(r.errors[0].message.find("at least 1 and at most 179"), std::string::npos) << r.errors[0].message;
  }
}

}  // namespace
}  // namespace lightlab
