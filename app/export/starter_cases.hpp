#pragma once

// The test cases of an assignment starter (`lightlab export-webgl --starter`):
// each exercise case's scene as the page's check draws it, and the pixels
// `lightlab grade` would hold the student's picture to, drawn the grader's
// way (render/exercise_case_grader: the shipped shaders, each object's
// interior by its coverage) at the page's smaller size.

#include "export/webgl_page.hpp"
#include "render/mesh_library.hpp"

#include "lightlab/exercise.hpp"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace lightlab {

struct StarterCases {
  std::vector<StarterCase> cases;
  /// "cases[1]: objects[0]: duck.glb: ..." for a case the page cannot draw.
  std::vector<std::string> errors;
  bool ok() const { return errors.empty(); }
};

/// Every case of `exercise`, its meshes added to `meshes` (one that is there
/// already is used again), glTF models read relative to `folder` (the
/// exercise's). Draws in the GL context that is current, at `size`×`size`.
StarterCases renderStarterCases(const Exercise& exercise, const std::filesystem::path& folder, MeshLibrary& library,
                                std::vector<ExportMesh>& meshes, int size = kStarterImageSize);

/// The starter of `exercise`, read from `input` (builtin:exercise-ID or a
/// file, whose folder its cases' models are read from), as `lightlab
/// export-webgl --starter` and the viewer's File ▸ Export as WebGL page…
/// make it: its cases drawn in the current GL context (renderStarterCases)
/// and named in the page as builtin:ID or the file's name, never a folder of
/// this machine. Nullopt with one error a line, "INPUT: cases[1]: ...", when
/// a case cannot be drawn.
std::optional<StarterInput> starterInputFor(const Exercise& exercise, const std::string& input, MeshLibrary& library,
                                            std::vector<ExportMesh>& meshes, std::vector<std::string>* errors);

}  // namespace lightlab
