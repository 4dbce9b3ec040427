#include "viewer/webgl_export.hpp"

#include "export/export_meshes.hpp"
#include "export/starter_cases.hpp"
#include "io/atomic_file.hpp"
#include "viewer/model_open.hpp"

#include "scene_input.hpp"

#include "lightlab/builtin_exercises.hpp"
#include "lightlab/formatted.hpp"
#include "lightlab/text_translations.hpp"
#include "lightlab/translation.hpp"

#include <cctype>

namespace lightlab {

namespace fs = std::filesystem;

WebglPage viewerWebglPage(const Scene& scene, const fs::path& base, const std::string& title,
                          const MeshLibrary& viewerMeshes, const ShaderFileSource& shaders,
                          const ViewerStarter* starter) {
  // As the scene's file names its models, so the page's comments and
  // messages are the CLI's ("objects[0]: models/duck.glb"), not this machine's paths.
  const Scene named = gltfPathsForFolder(scene, base);
  MeshLibrary library;
  library.setTessellation(viewerMeshes.tessellation());
  library.setGltfOptions(viewerMeshes.gltfOptions());
  ExportMeshes meshes = collectExportMeshes(named, library, base);
  WebglPage page;
  if (!meshes.ok()) {
    page.errors = std::move(meshes.errors);
    return page;
  }
  std::string error;
  const std::optional<WebglPageTemplates> templates = loadWebglPageTemplates(shaders, &error);
  if (!templates) {
    page.errors.push_back(error);
    return page;
  }
  WebglPageInput input{named, std::move(meshes.meshes), std::move(meshes.objectMeshes), meshes.sceneBounds, title};
  if (starter) {
    // As `lightlab export-webgl --starter` draws them, at the grader's tessellation.
    MeshLibrary caseLibrary;
    input.starter = starterInputFor(starter->exercise, starter->input, caseLibrary, input.meshes, &page.errors);
    if (!input.starter) {
      return page;
    }
  }
  return makeWebglPage(input, *templates);
}

void fillStarterChoices(WebglExportUi& ui, const Exercise* open, const std::string& openInput) {
  ui.exerciseInputs.clear();
  ui.exerciseTitles.clear();
  if (open) {
    ui.exerciseInputs.push_back(openInput);
    // TRANSLATORS: an exercise's title in File > Export as WebGL page's list of exercises.
    ui.exerciseTitles.push_back(
        formatted(i18n::tr("%s (the open exercise)"), shownText(open->title, open->titleTranslations).c_str()));
  }
  for (const BuiltinExercise& b : builtinExercises()) {
    std::string input = std::string(kBuiltinPrefix) + std::string(b.id);
    if (!open || input != openInput) {
      ui.exerciseInputs.push_back(std::move(input));
      ui.exerciseTitles.push_back(shownText(b.exercise.title, b.exercise.titleTranslations));
    }
  }
  ui.titlesLanguage = i18n::languageGeneration();
}

std::optional<ViewerStarter> starterFor(const std::string& input, const Exercise* open, const std::string& openInput) {
  if (open && input == openInput) {
    return ViewerStarter{*open, openInput};
  }
  if (input.starts_with(kBuiltinPrefix)) {
    if (std::optional<Exercise> builtin = findBuiltinExercise(input.substr(kBuiltinPrefix.size()))) {
      return ViewerStarter{std::move(*builtin), input};
    }
  }
  return std::nullopt;
}

std::optional<std::string> writeWebglPage(const fs::path& path, const WebglPage& page) {
  if (path.extension() != ".html" && path.extension() != ".htm") {
    return path.filename().string() + ": expected a .html file (a web page)";
  }
  return writeTextAtomically(path, page.html);
}

std::string webglPageTitle(const std::string& sceneName) {
  const fs::path name(sceneName);
  const std::string extension = name.extension().string();
  for (const char* file : {".json", ".png", ".gltf", ".glb"}) {
    if (extension == file && !name.stem().empty()) {
      return name.stem().string();
    }
  }
  return sceneName.empty() ? std::string("scene") : sceneName;
}

fs::path suggestedWebglPagePath(const std::string& title, const std::string& lastFile) {
  // Letters, digits, '.', '_' and '-' as they are; any other run of
  // characters (spaces, brackets) one '-': "Point-lighted cube (slides)"
  // -> "Point-lighted-cube-slides.html".
  std::string stem;
  for (const char c : title) {
    const bool kept = std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' || c == '-';
    if (kept) {
      stem += c;
    } else if (!stem.empty() && stem.back() != '-') {
      stem += '-';
    }
  }
  while (!stem.empty() && (stem.back() == '-' || stem.back() == '.')) {
    stem.pop_back();
  }
  const fs::path name = (stem.empty() ? std::string("scene") : stem) + ".html";
  return lastFile.empty() ? name : fs::path(lastFile).parent_path() / name;
}

bool ExportedShaders::update(const Scene& scene) {
  if (m_made && m_lighting == scene.lighting && m_lights == scene.lights) {
    return false;
  }
  m_made = true;
  m_lighting = scene.lighting;
  m_lights = scene.lights;
  ++m_generation;
  m_vertex.clear();
  m_fragment.clear();
  m_error.clear();
  if (!m_templates) {
    m_templates = loadWebglPageTemplates(m_shaders, &m_error);  // tried again at the next change or reload()
    if (!m_templates) {
      return true;
    }
  }
  // The page of the scene's lighting and lights with one triangle: its
  // shaders are the whole scene's (they are specialised to nothing else;
  // tests/viewer's webgl_export_test checks them against the pages of whole
  // scenes), and no mesh is loaded or encoded to make them.
  WebglPageInput input;
  input.scene.lighting = scene.lighting;
  input.scene.lights = scene.lights;
  input.scene.objects = {SceneObject{}};
  TriangleMesh triangle;
  triangle.positions = {{0.0f, 0.0f, 0.0f}, {1.0f, 0.0f, 0.0f}, {0.0f, 1.0f, 0.0f}};
  triangle.normals = {{0.0f, 0.0f, 1.0f}, {0.0f, 0.0f, 1.0f}, {0.0f, 0.0f, 1.0f}};
  triangle.indices = {0, 1, 2};
  input.meshes = {ExportMesh{"triangle", std::move(triangle)}};
  input.objectMeshes = {0};
  const WebglPage page = makeWebglPage(input, *m_templates);
  m_vertex = page.vertexShader;
  m_fragment = page.fragmentShader;
  for (const std::string& e : page.errors) {
    m_error += (m_error.empty() ? "" : "\n") + e;
  }
  return true;
}

void ExportedShaders::reload() {
  m_templates.reset();
  m_made = false;
}

}  // namespace lightlab
