#pragma once

// The scene as one plain WebGL program (issue 25): a self-contained HTML
// file with a vertex and a fragment shader specialised to the scene (its
// lighting model, shading mode, light kinds and counts), a few dozen lines of
// JavaScript with the matrices written out, and the meshes' data. It draws
// what LightLab draws: the scene contract's equation, the camera at the
// window's aspect. No GL here: text in, text out.

#include "render/shader_source.hpp"

#include "lightlab/camera.hpp"
#include "lightlab/exercise.hpp"
#include "lightlab/mesh.hpp"
#include "lightlab/scene.hpp"

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace lightlab {

/// A page's meshes are drawn with 16-bit indices, which WebGL 1 draws
/// without an extension: at most this many vertices per mesh.
inline constexpr std::size_t kMaxExportMeshVertices = 65536;
/// Vertices over all of a page's meshes: 24 bytes each, base64 in the file,
/// keeps a page under about 12 MB.
inline constexpr std::size_t kMaxExportVertices = 262144;

/// The template files of a page (shaders/webgl_export/; see export/page_template.hpp).
struct WebglPageTemplates {
  std::string page;      ///< page.html: the HTML and JavaScript
  std::string vertex;    ///< lit.vert
  std::string fragment;  ///< lit.frag
  std::string lighting;  ///< lighting.glsl: the equation, in whichever stage lights
  std::string check;     ///< check.js: a starter page's check (StarterInput)
};

/// The templates read through `source` (embedded, or the folder
/// LIGHTLAB_SHADER_DIR names); nullopt with `*error` naming a missing file.
std::optional<WebglPageTemplates> loadWebglPageTemplates(const ShaderFileSource& source, std::string* error);

/// One mesh of a page, in the object space of the objects that draw it (a
/// glTF model's node matrices already applied).
struct ExportMesh {
  std::string name;  ///< "sphere", "models/duck.glb": in comments and messages
  TriangleMesh mesh;
};

/// A starter page's cases are drawn and compared at this size, square: half
/// the grader's, so that the reference pixels keep the page small.
inline constexpr int kStarterImageSize = 128;

/// One test case of a starter page: what its check draws, and the pixels
/// `lightlab grade` would compare the student's picture with.
struct StarterCase {
  std::string name;  ///< the exercise's case name
  std::string hint;
  Scene scene;  ///< the case's scene, its camera as drawn (a framed camera framed at aspect 1)
  std::vector<std::size_t> objectMeshes;  ///< for each of scene.objects, an index into WebglPageInput::meshes
  /// The shipped shaders' picture, size×size RGBA, top row first.
  std::vector<std::uint8_t> reference;
  /// The pixels compared, 1 or 0 (top row first): each object's interior, as grading's.
  std::vector<std::uint8_t> mask;
};

/// `lightlab export-webgl --starter EXERCISE`: the page with the exercise's
/// function as its stub, and a check of the student's function against the
/// cases' reference pixels.
struct StarterInput {
  Exercise exercise;
  std::string exerciseInput;       ///< "builtin:exercise-ID" or the exercise file's name, as the page quotes it
  std::vector<StarterCase> cases;  ///< one per exercise case, in its order
  int size = kStarterImageSize;
};

struct WebglPageInput {
  Scene scene;
  std::vector<ExportMesh> meshes;
  /// For each of scene.objects, its mesh: an index into `meshes`.
  std::vector<std::size_t> objectMeshes;
  /// The objects' world bounds as LightLab frames them (MeshLibrary::sceneBounds):
  /// used when scene.camera.frame is set.
  Aabb sceneBounds;
  std::string title = "LightLab scene";
  /// Set for an assignment starter (--starter).
  std::optional<StarterInput> starter{};
};

struct WebglPage {
  std::string html;  ///< empty when there are errors
  /// The page's two shaders as written into it (GLSL ES 1.00).
  std::string vertexShader;
  std::string fragmentShader;
  /// Why no page could be made, e.g. "objects[0]: models/scan.glb: 70000
  /// vertices; an exported page draws at most 65536 per mesh (16-bit indices,
  /// which WebGL 1 draws without an extension)".
  std::vector<std::string> errors;
  bool ok() const { return errors.empty(); }
};

/// The line of a starter page's shaders that the student's function takes the place of.
inline constexpr std::string_view kYourFunctionLine =
    "// ---- your function (the script \"your-function\") goes here ----";

/// The page for `input`. Refuses (errors set, no html) a mesh over
/// kMaxExportMeshVertices, meshes over kMaxExportVertices in all, an object
/// whose model matrix has no normal matrix, templates that do not expand,
/// and a starter whose function the scene's shaders would never call (the
/// Phong term in a Blinn-Phong scene, a point light's in one with none).
WebglPage makeWebglPage(const WebglPageInput& input, const WebglPageTemplates& templates);

}  // namespace lightlab
