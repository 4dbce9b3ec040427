#pragma once

// File ▸ Export as WebGL page… and Teach ▸ Show code: the viewer's scene as
// the plain WebGL page of export/webgl_page.hpp, the page `lightlab
// export-webgl` writes for the same scene file.

#include "export/webgl_page.hpp"
#include "render/mesh_library.hpp"
#include "render/shader_source.hpp"
#include "ui/webgl_export_window.hpp"

#include "lightlab/exercise.hpp"
#include "lightlab/scene.hpp"

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace lightlab {

/// An assignment starter's exercise as the viewer has it: File ▸ Export as
/// WebGL page…'s "Assignment starter" (ui/webgl_export_window.hpp).
struct ViewerStarter {
  Exercise exercise;
  std::string input;  ///< builtin:exercise-ID or its file (export/starter_cases' starterInputFor)
};

/// The page for the viewer's `scene` (its glTF paths absolute, as the
/// viewer keeps them; they are named in the page relative to `base`, the
/// scene file's folder, as in the file). Its meshes are loaded afresh at the
/// tessellation and with the glTF options of `viewerMeshes`, so a page
/// exported while the view shows a simplified copy still has the full mesh,
/// and the Comparisons window's segments are the page's. `title` is the
/// page's <title>. With `starter`, the page is its assignment starter (the
/// scene's shaders with the exercise's function left as a stub, and a check
/// of it against the cases' reference pixels, drawn here: call it while a
/// GL context is current, and bind the window's framebuffer again after).
/// Errors as makeWebglPage, collectExportMeshes and renderStarterCases give them.
WebglPage viewerWebglPage(const Scene& scene, const std::filesystem::path& base, const std::string& title,
                          const MeshLibrary& viewerMeshes, const ShaderFileSource& shaders,
                          const ViewerStarter* starter = nullptr);

/// Fills `ui`'s list of exercises for a starter: the one open in the
/// viewer (`open`, read from `openInput`; null for none), then each
/// built-in not already listed, by their titles in the current language.
void fillStarterChoices(WebglExportUi& ui, const Exercise* open, const std::string& openInput);

/// The exercise read from `input` (a choice of the list) as a starter: a
/// built-in by its builtin:ID, else the open exercise when `openInput` is
/// its input. Nullopt when it is neither (the open exercise closed while
/// the window was open).
std::optional<ViewerStarter> starterFor(const std::string& input, const Exercise* open, const std::string& openInput);

/// Writes `page` (ok()) to `path` whole or not at all (io/atomic_file).
/// Nullopt, or why not, naming the file and what was expected:
///   "notes.txt: expected a .html file (a web page)"
///   "out/page.html: cannot write: folder 'out' does not exist"
std::optional<std::string> writeWebglPage(const std::filesystem::path& path, const WebglPage& page);

/// The page's title for a scene the viewer calls `sceneName`: a file's name
/// without its extension ("highlight.json" -> "highlight", as `lightlab
/// export-webgl highlight.json` names it), else the name itself (a
/// built-in's title).
std::string webglPageTitle(const std::string& sceneName);

/// Where the dialog first offers to write the page: `title` as a file name
/// ending in .html, in the folder of `lastFile` (the last scene opened or
/// saved) when there is one.
std::filesystem::path suggestedWebglPagePath(const std::string& title, const std::string& lastFile);

/// Teach ▸ Show code's text: the two shaders File ▸ Export as WebGL page…
/// writes for a scene. They are specialised to the scene's lighting (model,
/// shading, normalisation) and its lights (kinds, counts, attenuation), and
/// to nothing else, so they are made again only when those changed, not on
/// every frame nor on an object's or the camera's edit.
class ExportedShaders {
 public:
  explicit ExportedShaders(ShaderFileSource shaders = ShaderFileSource::fromEnvironment())
      : m_shaders(std::move(shaders)) {}

  /// Makes the shaders for `scene` if its lighting or lights changed since
  /// the last call (or reload() was called). True when they were made again.
  bool update(const Scene& scene);
  /// The templates are read again at the next update() (a shader file changed, F5).
  void reload();

  /// GLSL ES 1.00, exactly as the page holds them; empty when `error()` says why.
  const std::string& vertex() const { return m_vertex; }
  const std::string& fragment() const { return m_fragment; }
  const std::string& error() const { return m_error; }
  /// Counts the times the shaders were made.
  std::uint64_t generation() const { return m_generation; }

 private:
  ShaderFileSource m_shaders;
  std::optional<WebglPageTemplates> m_templates;
  bool m_made = false;  // for m_lighting and m_lights
  LightingSettings m_lighting;
  std::vector<Light> m_lights;
  std::string m_vertex, m_fragment, m_error;
  std::uint64_t m_generation = 0;
};

}  // namespace lightlab
