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

}  // namespace lightlab
