// `lightlab export-webgl` as a user runs it: exit codes, messages, the page
// written whole or not at all. What the page draws is tested in Chromium
// (tests/web/export_webgl_test.mjs); what it holds, in tests/export.

#include "cli/run_lightlab.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <unistd.h>

namespace lightlab {
namespace {

namespace fs = std::filesystem;

using cli_test::run;
using cli_test::slurp;

class ExportWebglCli : public ::testing::Test {
 protected:
  void SetUp() override {
    m_dir = fs::temp_directory_path() / ("lightlab-export-cli-" + std::to_string(::getpid()) + "-" +
                                         ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(m_dir);
    fs::create_directories(m_dir);
  }
  void TearDown() override { fs::remove_all(m_dir); }

  fs::path write(const std::string& name, const std::string& text) const {
    fs::path p = m_dir / name;
    std::ofstream(p) << text;
    return p;
  }
  static std::string q(const fs::path& p) { return "'" + p.string() + "'"; }
  std::vector<std::string> files() const {
    std::vector<std::string> out;
    for (const auto& e : fs::directory_iterator(m_dir)) {
      out.push_back(e.path().filename().string());
    }
    std::sort(out.begin(), out.end());
    return out;
  }

  fs::path m_dir;
};

TEST_F(ExportWebglCli, WritesOnePageAndNamesItOnStandardOutput) {
  const fs::path out = m_dir / "cube.html";
  const auto r = run("export-webgl builtin:slides-point-lighted-cube -o " + q(out));
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_EQ(r.output, out.string() + "\n");
  const std::string page = slurp(out);
  EXPECT_TRUE(page.starts_with("<!DOCTYPE html>"));
  EXPECT_NE(page.find("<title>slides-point-lighted-cube</title>"), std::string::npos);
  EXPECT_EQ(files(), std::vector<std::string>{"cube.html"});  // no temporary left beside it
}

TEST_F(ExportWebglCli, ABadSceneNamesTheFileTheKeyPathAndWhatWasExpectedAndWritesNothing) {
  const fs::path scene = write("bad.json", R"({"version": 1, "objects": [{"material": {"shinines": 3}}]})");
  const auto r = run("export-webgl " + q(scene) + " -o " + q(m_dir / "page.html"));
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.output.find("bad.json"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("objects[0].material.shinines: unknown key"), std::string::npos) << r.output;
  EXPECT_EQ(files(), std::vector<std::string>{"bad.json"});
}

TEST_F(ExportWebglCli, AModelThatDoesNotLoadIsNamedWithItsObjectAndNothingIsWritten) {
  const fs::path scene = write("scene.json", R"({"version": 1, "objects": [{"mesh": "sphere"},
    {"mesh": {"gltf": "missing.glb"}}]})");
  const auto r = run("export-webgl " + q(scene) + " -o " + q(m_dir / "page.html"));
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.output.find("scene.json: objects[1]: "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("missing.glb"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("nothing written to"), std::string::npos) << r.output;
  EXPECT_EQ(files(), std::vector<std::string>{"scene.json"});
}

TEST_F(ExportWebglCli, OnlyAnHtmlFileIsWritten) {
  const auto r = run("export-webgl builtin:default -o " + q(m_dir / "page.png"));
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.output.find("page.png: expected a .html file"), std::string::npos) << r.output;
  EXPECT_TRUE(files().empty());
}

TEST_F(ExportWebglCli, AFolderThatDoesNotExistIsAFailedWriteNamingIt) {
  const auto r = run("export-webgl builtin:default -o " + q(m_dir / "no-such-folder" / "page.html"));
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.output.find("no-such-folder"), std::string::npos) << r.output;
  EXPECT_TRUE(files().empty());
}

TEST_F(ExportWebglCli, AFailedExportLeavesThePageThatWasThere) {
  const fs::path out = write("page.html", "the page from before\n");
  const fs::path scene = write("bad.json", R"({"version": 2})");
  EXPECT_EQ(run("export-webgl " + q(scene) + " -o " + q(out)).exitCode, 1);
  EXPECT_EQ(slurp(out), "the page from before\n");
}

TEST_F(ExportWebglCli, MissingArgumentsAreBadUsage) {
  EXPECT_EQ(run("export-webgl builtin:default").exitCode, 2);
  EXPECT_EQ(run("export-webgl -o " + q(m_dir / "page.html")).exitCode, 2);
  EXPECT_EQ(run("export-webgl " + q(m_dir / "no-such-scene.json") + " -o " + q(m_dir / "page.html")).exitCode, 2);
  EXPECT_TRUE(files().empty());
}

// ---- --starter: an exercise's stub, and the check of it (its pixels drawn headless) ----

TEST_F(ExportWebglCli, AStarterIsThePageWithTheExercisesStubAndItsCheck) {
  const fs::path out = m_dir / "specular.html";
  const auto r = run("export-webgl builtin:default -o " + q(out) + " --starter builtin:exercise-phong-specular");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_EQ(r.output, out.string() + "\n");
  const std::string page = slurp(out);
  EXPECT_NE(page.find("<script id=\"your-function\" type=\"x-shader/x-glsl\">\n// TODO: The Phong specular term"),
            std::string::npos);
  EXPECT_NE(page.find("float specularTerm(vec3 n, vec3 l, vec3 v, float alpha) {\n  return 0.0;  // TODO\n}"),
            std::string::npos);
  EXPECT_NE(page.find("<summary>Check: The Phong specular term</summary>"), std::string::npos);
  std::size_t cases = 0;
  for (std::size_t at = page.find("    reference: '"); at != std::string::npos;
       at = page.find("    reference: '", at + 1)) {
    ++cases;
  }
  EXPECT_EQ(cases, 3u);  // one per case of the exercise
  EXPECT_EQ(files(), std::vector<std::string>{"specular.html"});
}

TEST_F(ExportWebglCli, AStarterOfAnUnknownExerciseIsBadUsageAndWritesNothing) {
  const auto r = run("export-webgl builtin:default -o " + q(m_dir / "page.html") + " --starter builtin:exercise-none");
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.output.find("exercise-none"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("nothing written to"), std::string::npos) << r.output;
  EXPECT_TRUE(files().empty());
}

TEST_F(ExportWebglCli, AStarterOnASceneThatNeverCallsTheFunctionFailsAndWritesNothing) {
  const fs::path scene = write("blinn.json", R"({"version": 1, "lighting": {"model": "blinn-phong"}})");
  const auto r =
      run("export-webgl " + q(scene) + " -o " + q(m_dir / "page.html") + " --starter builtin:exercise-phong-specular");
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.output.find("blinn.json: lighting.model: exercise-phong-specular's specularTerm is Phong's term"),
            std::string::npos)
      << r.output;
  EXPECT_EQ(files(), std::vector<std::string>{"blinn.json"});
}

}  // namespace
}  // namespace lightlab
