#include "export/export_webgl_command.hpp"

#include "export/export_meshes.hpp"
#include "export/starter_cases.hpp"
#include "export/webgl_page.hpp"
#include "io/atomic_file.hpp"
#include "render/mesh_library.hpp"
#include "render/shader_source.hpp"
#include "scene_input.hpp"

#include "lightlab/exercise.hpp"

#include <filesystem>
#include <iostream>

namespace lightlab {

namespace fs = std::filesystem;

int runExportWebglCommand(const ExportWebglCommand& command, const GlContextMaker& makeContext) {
  const fs::path out(command.output);
  if (out.extension() != ".html" && out.extension() != ".htm") {
    std::cerr << "lightlab export-webgl: -o " << command.output << ": expected a .html file\n";
    return 1;
  }
  const SceneParseResult parsed = loadSceneInput(command.input);
  if (!parsed.ok()) {
    std::cerr << parsed.describe() << "\n";
    return 1;
  }
  const bool builtin = command.input.starts_with(kBuiltinPrefix);
  std::error_code ec;
  const fs::path folder = builtin ? fs::current_path(ec) : fs::path(command.input).parent_path();

  MeshLibrary library;
  ExportMeshes meshes = collectExportMeshes(*parsed.scene, library, folder);
  const auto report = [&](const std::vector<std::string>& problems) {
    for (const std::string& p : problems) {
      std::cerr << command.input << ": " << p << "\n";
    }
    std::cerr << "lightlab export-webgl: nothing written to " << command.output << "\n";
    return 1;
  };
  if (!meshes.ok()) {
    return report(meshes.errors);
  }
  std::string error;
  const std::optional<WebglPageTemplates> templates =
      loadWebglPageTemplates(ShaderFileSource::fromEnvironment(), &error);
  if (!templates) {
    return report({error});
  }
  WebglPageInput input{*parsed.scene, std::move(meshes.meshes), std::move(meshes.objectMeshes), meshes.sceneBounds,
                       builtin ? command.input.substr(kBuiltinPrefix.size()) : fs::path(command.input).stem().string()};
  if (!command.starter.empty()) {
    const ExerciseParseResult exercise = loadExercise(command.starter);
    if (!exercise.ok()) {
      std::cerr << exercise.describe() << "\n";
      std::cerr << "lightlab export-webgl: nothing written to " << command.output << "\n";
      return 2;
    }
    std::string contextError = "no GL context to draw the exercise's cases with";
    const std::shared_ptr<void> context = makeContext ? makeContext(&contextError) : nullptr;
    if (!context) {
      return report({contextError});
    }
    std::vector<std::string> problems;
    input.starter = starterInputFor(*exercise.exercise, command.starter, library, input.meshes, &problems);
    if (!input.starter) {
      for (const std::string& p : problems) {
        std::cerr << p << "\n";
      }
      std::cerr << "lightlab export-webgl: nothing written to " << command.output << "\n";
      return 1;
    }
  }
  const WebglPage page = makeWebglPage(input, *templates);
  if (!page.ok()) {
    return report(page.errors);
  }
  if (const std::optional<std::string> problem = writeTextAtomically(out, page.html)) {
    std::cerr << *problem << "\n";
    return 1;
  }
  std::cout << out.string() << "\n";
  return 0;
}

}  // namespace lightlab
