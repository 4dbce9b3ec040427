// File ▸ Export as WebGL page… and Teach ▸ Show code (viewer/webgl_export,
// ui/show_code_window): the viewer's page is `lightlab export-webgl`'s, Show
// code's shaders are the page's, made again only when what they depend on
// changed; the window's fields are read-only text of the page's mirror, with
// a Copy button each. Dear ImGui runs headless here (a context and a font
// atlas, no window and no GL).
#include "viewer/webgl_export.hpp"
#include "export/export_webgl_command.hpp"
#include "headless_imgui.hpp"
#include "ui/accessible_controls.hpp"
#include "ui/show_code_window.hpp"
#include "viewer/model_open.hpp"

#include "lightlab/builtin_exercises.hpp"
#include "lightlab/builtin_scenes.hpp"
#include "lightlab/scene_json.hpp"

#include <gtest/gtest.h>
#include <imgui.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <unistd.h>

namespace lightlab {
namespace {

namespace fs = std::filesystem;

const fs::path kData = LIGHTLAB_TEST_DATA_DIR;

Light light(LightType type, glm::vec3 where, glm::vec3 attenuation = {1.0f, 0.0f, 0.0f}) {
  Light l;
  l.type = type;
  l.position = where;
  l.direction = where;
  l.attenuation = attenuation;
  return l;
}

// Scenes whose shaders differ: each model and shading, both kinds of light,
// attenuation, energy normalisation, a glTF model.
std::vector<std::pair<std::string, Scene>> variedScenes() {
  std::vector<std::pair<std::string, Scene>> scenes;
  scenes.emplace_back("default", defaultScene());
  scenes.emplace_back("slides cube (per vertex)", findBuiltinScene("slides-point-lighted-cube").value());
  Scene blinn = defaultScene();
  blinn.lighting.model = LightingModel::BlinnPhong;
  blinn.lighting.normalisation = SpecularNormalisation::Energy;
  blinn.lights = {light(LightType::Point, {2, 3, 4}, {1.0f, 0.1f, 0.02f}), light(LightType::Directional, {-1, 1, 1})};
  scenes.emplace_back("blinn-phong, energy, attenuated point + directional", blinn);
  Scene directional = defaultScene();
  directional.lights = {light(LightType::Directional, {0, 1, 1}), light(LightType::Directional, {1, 0, 1})};
  directional.lighting.shading = ShadingMode::Vertex;
  scenes.emplace_back("two directional, per vertex", directional);
  Scene gltf = defaultScene();
  gltf.objects[0].mesh = GltfMeshRef{(kData / "gltf-samples/Box.gltf").string()};
  scenes.emplace_back("glTF box", gltf);
  return scenes;
}

WebglPage pageOf(const Scene& scene, const std::string& title = "test") {
  const MeshLibrary viewerMeshes;
  return viewerWebglPage(scene, kData, title, viewerMeshes, ShaderFileSource());
}

std::string fileText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

struct TempFolder {
  fs::path path = fs::temp_directory_path() / ("lightlab-webgl-export-test-" + std::to_string(::getpid()));
  TempFolder() { fs::create_directories(path); }
  ~TempFolder() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
};

TEST(ViewerWebglPage, IsThePageTheCommandLineWritesForTheSameSceneFile) {
  TempFolder tmp;
  Scene scene = variedScenes()[2].second;
  scene.objects.push_back(SceneObject{});
  scene.objects[1].mesh = GltfMeshRef{"model/Box.gltf"};  // relative to the scene file, as a file names it
  fs::create_directories(tmp.path / "model");
  fs::copy_file(kData / "gltf-samples/Box.gltf", tmp.path / "model/Box.gltf");  // its buffer inline
  const fs::path file = tmp.path / "highlight.json";
  std::ofstream(file) << sceneToJson(scene);
  ExportWebglCommand command;
  command.input = file.string();
  command.output = (tmp.path / "cli.html").string();
  ASSERT_EQ(runExportWebglCommand(command), 0);

  // The viewer keeps glTF paths absolute (viewer/scene_document); its page names them as the file does.
  const Scene inViewer = absoluteGltfPaths(scene, tmp.path);
  const MeshLibrary viewerMeshes;
  const WebglPage page = viewerWebglPage(inViewer, tmp.path, webglPageTitle("highlight.json"), viewerMeshes,
                                         ShaderFileSource::fromEnvironment());
  ASSERT_TRUE(page.ok()) << page.errors.front();
  EXPECT_EQ(page.html, fileText(tmp.path / "cli.html"));
  EXPECT_NE(page.html.find("model/Box.gltf"), std::string::npos);
  EXPECT_EQ(page.html.find(tmp.path.string()), std::string::npos) << "no path of this machine in the page";
}

TEST(ViewerWebglPage, UsesTheViewsTessellation) {
  MeshLibrary viewerMeshes;
  viewerMeshes.setTessellation({16, 8});
  const WebglPage coarse = viewerWebglPage(defaultScene(), kData, "t", viewerMeshes, ShaderFileSource());
  const WebglPage fine = pageOf(defaultScene());
  ASSERT_TRUE(coarse.ok() && fine.ok());
  EXPECT_LT(coarse.html.size() * 4, fine.html.size()) << "a 16-segment sphere is a small part of a 64-segment one";
}

TEST(ViewerWebglPage, AMeshOverTheLimitIsRefusedNamingTheObjectAndTheLimit) {
  MeshLibrary viewerMeshes;
  viewerMeshes.setTessellation({400, 200});  // 401 × 201 = 80 601 vertices
  const WebglPage page = viewerWebglPage(defaultScene(), kData, "t", viewerMeshes, ShaderFileSource());
  ASSERT_FALSE(page.ok());
  EXPECT_TRUE(page.html.empty());
  EXPECT_NE(page.errors.front().find("objects[0]: sphere: "), std::string::npos) << page.errors.front();
  EXPECT_NE(page.errors.front().find("at most 65536 per mesh"), std::string::npos) << page.errors.front();
}

TEST(ViewerWebglPage, AModelThatDoesNotLoadIsNamed) {
  Scene scene = defaultScene();
  scene.objects[0].mesh = GltfMeshRef{(kData / "no-such-model.glb").string()};
  const WebglPage page = pageOf(scene);
  ASSERT_FALSE(page.ok());
  EXPECT_NE(page.errors.front().find("no-such-model.glb"), std::string::npos) << page.errors.front();
}

TEST(WriteWebglPage, WritesThePageWholeOrNothing) {
  TempFolder tmp;
  const WebglPage page = pageOf(defaultScene());
  ASSERT_TRUE(page.ok());
  EXPECT_EQ(writeWebglPage(tmp.path / "page.html", page), std::nullopt);
  EXPECT_EQ(fileText(tmp.path / "page.html"), page.html);

  const auto missing = writeWebglPage(tmp.path / "no-folder" / "page.html", page);
  ASSERT_TRUE(missing);
  EXPECT_NE(missing->find("page.html"), std::string::npos) << *missing;
  EXPECT_FALSE(fs::exists(tmp.path / "no-folder"));

  const auto text = writeWebglPage(tmp.path / "notes.txt", page);
  ASSERT_TRUE(text);
  EXPECT_EQ(*text, "notes.txt: expected a .html file (a web page)");
  EXPECT_FALSE(fs::exists(tmp.path / "notes.txt"));
  EXPECT_EQ(std::distance(fs::directory_iterator(tmp.path), fs::directory_iterator()), 1)
      << "no temporary file left beside the page";
}

TEST(WebglPageTitle, IsTheSceneFilesNameAsTheCommandLineHasIt) {
  EXPECT_EQ(webglPageTitle("highlight.json"), "highlight");
  EXPECT_EQ(webglPageTitle("lecture.lightlab.json"), "lecture.lightlab");
  EXPECT_EQ(webglPageTitle("shot.png"), "shot");
  EXPECT_EQ(webglPageTitle("Duck.glb"), "Duck");
  EXPECT_EQ(webglPageTitle("Point-lighted cube (slides)"), "Point-lighted cube (slides)");
  EXPECT_EQ(webglPageTitle(""), "scene");
}

TEST(SuggestedWebglPagePath, IsTheTitleAsAFileNameBesideTheLastFile) {
  EXPECT_EQ(suggestedWebglPagePath("highlight", "/home/ann/scenes/highlight.json"),
            fs::path("/home/ann/scenes/highlight.html"));
  EXPECT_EQ(suggestedWebglPagePath("Point-lighted cube (slides)", ""), fs::path("Point-lighted-cube-slides.html"));
  EXPECT_EQ(suggestedWebglPagePath("???", ""), fs::path("scene.html"));
}

TEST(ExportedShaders, AreThePagesShadersForEveryKindOfScene) {
  for (const auto& [name, scene] : variedScenes()) {
    ExportedShaders shaders{ShaderFileSource()};
    ASSERT_TRUE(shaders.update(scene)) << name;
    const WebglPage page = pageOf(scene);
    ASSERT_TRUE(page.ok()) << name << ": " << page.errors.front();
    EXPECT_EQ(shaders.error(), "") << name;
    EXPECT_EQ(shaders.vertex(), page.vertexShader) << name;
    EXPECT_EQ(shaders.fragment(), page.fragmentShader) << name;
    EXPECT_NE(page.html.find(shaders.fragment()), std::string::npos) << name << ": as the page holds it";
  }
}

TEST(ExportedShaders, AreMadeAgainOnlyWhenTheLightingOrTheLightsChanged) {
  ExportedShaders shaders{ShaderFileSource()};
  Scene scene = defaultScene();
  ASSERT_TRUE(shaders.update(scene));
  const std::string phong = shaders.fragment();
  EXPECT_FALSE(shaders.update(scene)) << "a frame that changed nothing";
  scene.objects[0].material.shininess = 100.0f;
  scene.camera.eye.x += 1.0f;
  scene.background = glm::vec3(0.3f);
  EXPECT_FALSE(shaders.update(scene)) << "a material, the camera and the background are the page's numbers";
  EXPECT_EQ(shaders.generation(), 1u);

  scene.lighting.model = LightingModel::BlinnPhong;
  EXPECT_TRUE(shaders.update(scene));
  EXPECT_NE(shaders.fragment(), phong);
  EXPECT_NE(shaders.fragment().find("n·h"), std::string::npos);
  scene.lights.push_back(light(LightType::Directional, {0, 1, 0}));
  EXPECT_TRUE(shaders.update(scene));
  EXPECT_NE(shaders.fragment().find("u_LightDirection"), std::string::npos);
  shaders.reload();
  EXPECT_TRUE(shaders.update(scene)) << "after reload() (F5, a shader file changed)";
  EXPECT_EQ(shaders.generation(), 4u);
}

TEST(LineCount, CountsALastLineWithoutABreak) {
  EXPECT_EQ(lineCount(""), 0);
  EXPECT_EQ(lineCount("a"), 1);
  EXPECT_EQ(lineCount("a\n"), 1);
  EXPECT_EQ(lineCount("a\nb"), 2);
}

class ShowCodeWindowTest : public ::testing::Test {
 protected:
  void SetUp() override {
    test::startHeadlessImGui();
    ASSERT_TRUE(shaders.update(defaultScene()));
  }
  void TearDown() override { test::stopHeadlessImGui(); }

  ShaderCopy frame() {
    ImGui::NewFrame();
    accessible::beginFrame();
    ToolWindowArea area;
    area.view = ViewRect{380.0f, 20.0f, 900.0f, 700.0f};
    const ShaderCode code{&shaders.vertex(), &shaders.fragment(), shaders.error()};
    const ShaderCopy copy = showCodeWindow(code, teach, area);
    accessible::endFrame();
    ImGui::EndFrame();
    return copy;
  }

  static const accessible::Control* named(const std::string& name) {
    const auto& all = accessible::controls();
    const auto it = std::find_if(all.begin(), all.end(), [&](const accessible::Control& c) { return c.name == name; });
    return it == all.end() ? nullptr : &*it;
  }

  // A press from the page's mirror, as a click there sends it.
  static void press(const std::string& name) {
    const accessible::Control* control = named(name);
    ASSERT_NE(control, nullptr) << name;
    accessible::Input input;
    input.key = control->key;
    input.kind = accessible::Input::Kind::Activate;
    accessible::post(input);
  }

  ExportedShaders shaders{ShaderFileSource()};
  TeachState teach;
};

TEST_F(ShowCodeWindowTest, ShowsBothShadersAsReadOnlyTextOfTheMirror) {
  teach.codeOpen = true;
  frame();
  frame();  // a new window is measured on its first frame
  const accessible::Control* heading = named("Show code");
  ASSERT_NE(heading, nullptr);
  EXPECT_EQ(heading->role, accessible::Role::Heading);
  for (const auto& [name, text] :
       {std::pair{"Vertex shader", shaders.vertex()}, std::pair{"Fragment shader", shaders.fragment()}}) {
    const accessible::Control* field = named(name);
    ASSERT_NE(field, nullptr) << name;
    EXPECT_EQ(field->role, accessible::Role::TextField);
    EXPECT_TRUE(field->multiline && field->readOnly) << name;
    EXPECT_EQ(field->valueText, text) << name;
    EXPECT_GT(field->bottom - field->top, 3.0f * ImGui::GetTextLineHeight()) << name << ": several lines tall";
  }
  EXPECT_NE(named("Copy the vertex shader"), nullptr);
  EXPECT_NE(named("Copy the fragment shader"), nullptr);
  const accessible::Control* close = named("Close Show code");
  ASSERT_NE(close, nullptr) << "windowHeading's Close for the ×";
  EXPECT_TRUE(close->closesWindow) << "marked, so the page focuses it in any language";
  EXPECT_FALSE(named("Copy the vertex shader")->closesWindow);
  const std::string json = accessible::controlsJson(accessible::controls());
  EXPECT_NE(json.find("\"ro\":1"), std::string::npos) << "the page's text area is read-only";
  EXPECT_EQ(json.find("\"cw\":1"), json.rfind("\"cw\":1")) << "one Close";
  EXPECT_NE(json.find("\"cw\":1"), std::string::npos) << "the page learns which button closes the window";
}

TEST_F(ShowCodeWindowTest, CopyAsksForItsShaderAndTypingCannotChangeIt) {
  teach.codeOpen = true;
  frame();
  frame();
  const std::string before = shaders.fragment();
  press("Copy the fragment shader");
  accessible::Input typed;
  typed.key = named("Fragment shader")->key;
  typed.kind = accessible::Input::Kind::SetText;
  typed.text = "void main() {}";
  accessible::post(typed);
  EXPECT_EQ(frame(), ShaderCopy::Fragment);
  EXPECT_EQ(shaders.fragment(), before) << "a read-only field takes no text from the page";
  EXPECT_EQ(frame(), ShaderCopy::None);
  press("Copy the vertex shader");
  EXPECT_EQ(frame(), ShaderCopy::Vertex);
}

TEST_F(ShowCodeWindowTest, CloseClosesItAndAClosedWindowDrawsNothing) {
  teach.codeOpen = true;
  frame();
  frame();
  press("Close Show code");
  frame();
  EXPECT_FALSE(teach.codeOpen);
  frame();
  EXPECT_EQ(named("Vertex shader"), nullptr);
}

// The window's list of exercises for an assignment starter, and what a
// choice in it is made of.
TEST(WebglExportStarter, ListsTheOpenExerciseFirstThenTheBuiltinsOnce) {
  WebglExportUi none;
  fillStarterChoices(none, nullptr, "builtin:exercise-normal-matrix");
  ASSERT_EQ(none.exerciseInputs.size(), builtinExercises().size())
      << "nothing open: every built-in, a stale input aside";
  ASSERT_EQ(none.exerciseTitles.size(), none.exerciseInputs.size());
  EXPECT_EQ(none.exerciseInputs.front(), "builtin:exercise-point-light");
  EXPECT_EQ(none.exerciseTitles.front(), builtinExercises().front().exercise.title);

  const Exercise open = *findBuiltinExercise("exercise-attenuation");
  WebglExportUi opened;
  fillStarterChoices(opened, &open, "builtin:exercise-attenuation");
  ASSERT_EQ(opened.exerciseInputs.size(), builtinExercises().size()) << "the open built-in is listed once, first";
  EXPECT_EQ(opened.exerciseInputs.front(), "builtin:exercise-attenuation");
  EXPECT_EQ(opened.exerciseTitles.front(), open.title + " (the open exercise)");
  EXPECT_EQ(std::count(opened.exerciseInputs.begin(), opened.exerciseInputs.end(), "builtin:exercise-attenuation"), 1);

  WebglExportUi file;
  fillStarterChoices(file, &open, "/course/week3/mine.json");
  ASSERT_EQ(file.exerciseInputs.size(), builtinExercises().size() + 1) << "a file's exercise before all the built-ins";
  EXPECT_EQ(file.exerciseInputs.front(), "/course/week3/mine.json");

  file.starter = true;
  file.exercise = 2;
  ASSERT_NE(file.chosenStarter(), nullptr);
  EXPECT_EQ(*file.chosenStarter(), file.exerciseInputs[2]);
  file.starter = false;
  EXPECT_EQ(file.chosenStarter(), nullptr) << "the box unchecked: a plain page";
}

TEST(WebglExportStarter, AChoiceIsTheBuiltinOrTheOpenExercise) {
  const std::optional<ViewerStarter> builtin = starterFor("builtin:exercise-phong-specular", nullptr, "");
  ASSERT_TRUE(builtin);
  EXPECT_EQ(builtin->input, "builtin:exercise-phong-specular");
  EXPECT_EQ(builtin->exercise.title, findBuiltinExercise("exercise-phong-specular")->title);

  Exercise mine = *findBuiltinExercise("exercise-point-light");
  mine.title = "Week 3";
  const std::optional<ViewerStarter> open = starterFor("/course/week3/mine.json", &mine, "/course/week3/mine.json");
  ASSERT_TRUE(open);
  EXPECT_EQ(open->input, "/course/week3/mine.json");
  EXPECT_EQ(open->exercise.title, "Week 3");

  EXPECT_FALSE(starterFor("/course/week3/mine.json", nullptr, "")) << "the exercise closed while the window was open";
  EXPECT_FALSE(starterFor("builtin:exercise-nonesuch", nullptr, ""));
}

}  // namespace
}  // namespace lightlab
