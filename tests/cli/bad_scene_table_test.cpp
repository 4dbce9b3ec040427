// Every validation rule through the real binary, one row each: the exit code,
// the message (file, key path, what was expected) and that no output file,
// partial or temporary, is left behind.

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <sys/wait.h>
#include <unistd.h>

namespace {

namespace fs = std::filesystem;

struct BadCase {
  std::string name;
  std::string sceneText;  // written to <name>.json; empty: use `input` as given
  std::string input;      // used when sceneText is empty
  std::string output;     // relative to the test folder unless absolute
  int exitCode;
  std::string message;  // must appear on stderr
};

void PrintTo(const BadCase& c, std::ostream* os) {
  *os << c.name;
}

const BadCase kCases[] = {
    {"invalid_json", "{\"version\": 1,", "", "out.png", 1, "invalid_json.json: line 1, column 15: invalid JSON"},
    {"nan_literal", "{\"background\": [NaN, 0, 0]}", "", "out.png", 1,
     "nan_literal.json: line 1, column 17: invalid JSON"},
    {"infinite_number", "{\"background\": [1e999, 0, 0]}", "", "out.png", 1,
     "infinite_number.json: background[0]: expected a finite number"},
    {"unknown_top_level_key", "{\"lightz\": []}", "", "out.png", 1, "unknown_top_level_key.json: lightz: unknown key"},
    {"unknown_nested_key", R"({"objects": [{"material": {"shinines": 5}}]})", "", "out.png", 1,
     "objects[0].material.shinines: unknown key (expected one of: ka, kd, ks, shininess)"},
    {"wrong_type_string_for_number", R"({"objects": [{"material": {"shininess": "high"}}]})", "", "out.png", 1,
     "objects[0].material.shininess: expected a number, got a string"},
    {"wrong_type_object_for_array", "{\"lights\": {}}", "", "out.png", 1,
     "lights: expected an array of 1 to 8 lights, got an object"},
    {"wrong_vector_length", R"({"camera": {"eye": [1, 2]}})", "", "out.png", 1,
     "camera.eye: expected an array of 3 numbers, got an array of 2"},
    {"shininess_out_of_range", R"({"objects": [{"material": {"shininess": 10001}}]})", "", "out.png", 1,
     "objects[0].material.shininess: expected a number at least 0 and at most 10000, got 10001"},
    {"reflectance_out_of_range", R"({"objects": [{"material": {"kd": [1.5, 0, 0]}}]})", "", "out.png", 1,
     "objects[0].material.kd[0]: expected a number at least 0 and at most 1, got 1.5"},
    {"negative_light_colour", R"({"lights": [{"diffuse": [-1, 0, 0]}]})", "", "out.png", 1,
     "lights[0].diffuse[0]: expected a number at least 0"},
    {"no_lights", "{\"lights\": []}", "", "out.png", 1, "lights: expected 1 to 8 lights, got 0"},
    {"nine_lights", "{\"lights\": [{},{},{},{},{},{},{},{},{}]}", "", "out.png", 1,
     "lights: expected 1 to 8 lights, got 9"},
    {"no_objects", "{\"objects\": []}", "", "out.png", 1, "objects: expected at least one object"},
    {"attenuation_all_zero", R"({"lights": [{"attenuation": [0, 0, 0]}]})", "", "out.png", 1,
     "lights[0].attenuation: expected [a, b, c] not all zero"},
    {"directional_with_position", R"({"lights": [{"type": "directional", "position": [1, 2, 3]}]})", "", "out.png", 1,
     "lights[0].position: a directional light has no position"},
    {"zero_light_direction", R"({"lights": [{"type": "directional", "direction": [0, 0, 0]}]})", "", "out.png", 1,
     "lights[0].direction: expected a non-zero vector"},
    {"bad_light_type", R"({"lights": [{"type": "spot"}]})", "", "out.png", 1,
     R"(lights[0].type: expected one of "point", "directional", got "spot")"},
    {"bad_model", R"({"lighting": {"model": "blinn"}})", "", "out.png", 1,
     R"(lighting.model: expected one of "phong", "blinn-phong", got "blinn")"},
    {"bad_mesh", R"({"objects": [{"mesh": "teapot"}]})", "", "out.png", 1,
     R"(objects[0].mesh: expected one of "cube", "sphere", "torus", "plane", got "teapot")"},
    {"zero_rotation_axis", R"({"objects": [{"transforms": [{"rotate": {"angle_deg": 90, "axis": [0, 0, 0]}}]}]})", "",
     "out.png", 1, "objects[0].transforms[0].rotate.axis: expected a non-zero vector"},
    {"zero_scale", R"({"objects": [{"transforms": [{"scale": [1, 0, 1]}]}]})", "", "out.png", 1,
     "objects[0].transforms[0].scale[1]: expected a non-zero scale factor"},
    {"two_ops_in_one_transform", R"({"objects": [{"transforms": [{"scale": 2, "translate": [0, 0, 0]}]}]})", "",
     "out.png", 1, "objects[0].transforms[0]: expected an object with exactly one of"},
    {"far_not_beyond_near", R"({"camera": {"near": 10, "far": 5}})", "", "out.png", 1,
     "camera.far: expected far greater than near"},
    {"eye_on_target", R"({"camera": {"eye": [0, 0, 0], "target": [0, 0, 0]}})", "", "out.png", 1,
     "camera.target: expected a target different from the eye"},
    {"version_two", "{\"version\": 2}", "", "out.png", 1, "version: expected 1"},
    {"empty_gltf_path", R"({"objects": [{"mesh": {"gltf": ""}}]})", "", "out.png", 1,
     "objects[0].mesh.gltf: expected a file path, got an empty string"},
    {"missing_gltf_file", R"({"objects": [{"mesh": {"gltf": "nowhere.glb"}}]})", "", "out.png", 1, "nowhere.glb"},
    {"missing_scene_file", "", "missing.json", "out.png", 1, "missing.json: no such file"},
    {"folder_as_scene_file", "", ".", "out.png", 1, "is a folder, expected a scene file"},
    {"unreadable_scene_file", "", "/proc/self/mem", "out.png", 1, "/proc/self/mem: read error"},
    {"unknown_builtin", "", "builtin:nope", "out.png", 1, "builtin:nope: no such built-in scene"},
    {"output_not_writable", "{}", "", "/proc/self/lightlab-out.png", 1, "/proc/self/lightlab-out.png: cannot write"},
    {"output_folder_missing", "{}", "", "no-such-folder/out.png", 1, "folder"},
    {"output_not_png", "{}", "", "out.jpg", 2, "expected a .png file or a folder"},
};

class BadScene : public ::testing::TestWithParam<BadCase> {
 protected:
  void SetUp() override {
    m_dir = fs::temp_directory_path() / ("lightlab-bad-" + std::to_string(::getpid()) + "-" + GetParam().name);
    fs::remove_all(m_dir);
    fs::create_directories(m_dir);
  }
  void TearDown() override { fs::remove_all(m_dir); }
  fs::path m_dir;
};

TEST_P(BadScene, ExitsWithClearMessageAndWritesNothing) {
  const BadCase& c = GetParam();
  std::string input = c.input;
  if (!c.sceneText.empty()) {
    input = (m_dir / (c.name + ".json")).string();
    std::ofstream(input) << c.sceneText;
  }
  const bool absoluteOutput = !c.output.empty() && c.output.front() == '/';
  const fs::path output = absoluteOutput ? fs::path(c.output) : m_dir / c.output;
  const std::string command = "cd '" + m_dir.string() + "' && env -u DISPLAY '" + LIGHTLAB_BINARY + "' render '" +
                              input + "' -o '" + output.string() + "' --width 32 --height 24 2>&1 >/dev/null";
  std::string stderrText;
  FILE* pipe = popen(command.c_str(), "r");
  ASSERT_TRUE(pipe);
  char buffer[4096];
  while (std::size_t n = std::fread(buffer, 1, sizeof buffer, pipe))
    stderrText.append(buffer, n);
  const int status = pclose(pipe);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), c.exitCode) << stderrText;
  EXPECT_NE(stderrText.find(c.message), std::string::npos) << "stderr was: " << stderrText;
  EXPECT_EQ(stderrText.find("terminate called"), std::string::npos) << stderrText;
  // Nothing written: only the scene file we made is in the folder.
  for (const auto& entry : fs::directory_iterator(m_dir)) {
    EXPECT_EQ(entry.path().extension(), ".json") << "left behind: " << entry.path();
  }
  EXPECT_FALSE(fs::exists(output));
}

INSTANTIATE_TEST_SUITE_P(Rules, BadScene, ::testing::ValuesIn(kCases),
                         [](const ::testing::TestParamInfo<BadCase>& param) { return param.param.name; });

}  // namespace
