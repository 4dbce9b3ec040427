#include "export/starter_cases.hpp"

#include "export/export_meshes.hpp"
#include "render/exercise_case_grader.hpp"
#include "render/offscreen_render.hpp"
#include "render/scene_renderer.hpp"
#include "render/shader_source.hpp"
#include "scene_input.hpp"

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <memory>

namespace lightlab {

namespace {

bool sameMesh(const ExportMesh& a, const ExportMesh& b) {
  return a.name == b.name && a.mesh.positions == b.mesh.positions && a.mesh.normals == b.mesh.normals &&
         a.mesh.indices == b.mesh.indices;
}

// The scene drawn with each object's unit normal as its colour: its
// positive components (x, y, z as R, G, B) for `sign` 1, its negative ones
// for -1, from three directional lights of one colour each.
Scene normalScene(Scene scene, float sign) {
  scene.background = glm::vec3(0.0f);
  scene.lights.clear();
  for (int axis = 0; axis < 3; ++axis) {
    Light light;
    light.type = LightType::Directional;
    light.direction = glm::vec3(0.0f);
    light.direction[axis] = sign;
    light.ambient = glm::vec3(0.0f);
    light.diffuse = glm::vec3(0.0f);
    light.diffuse[axis] = 1.0f;
    light.specular = glm::vec3(0.0f);
    scene.lights.push_back(light);
  }
  scene.lighting.shading = ShadingMode::Fragment;
  scene.lighting.normalisation = SpecularNormalisation::None;
  for (SceneObject& o : scene.objects) {
    o.material.ka = glm::vec3(0.0f);
    o.material.kd = glm::vec3(1.0f);
    o.material.ks = glm::vec3(0.0f);
  }
  return scene;
}

// `mask` without the pixels within `margin` of a face edge: where the normal
// jumps between neighbouring pixels (a cube's edges), which face a pixel
// takes is the rasteriser's choice, and another GPU's may differ from the
// one that drew the reference. (The grader compares its own renders, one
// rasteriser's; LightLab's browser tests leave out the same pixels.)
void leaveOutFaceEdges(std::vector<std::uint8_t>& mask, const std::vector<RgbaImage>& normals, int size, int margin) {
  constexpr int kJump = 48;  // of 255: a smooth surface's normal turns by far less from pixel to pixel
  const auto at = [size](int x, int y) { return static_cast<std::size_t>(y) * static_cast<std::size_t>(size) + x; };
  std::vector<std::uint8_t> edge(mask.size(), 0);
  for (int y = 0; y < size; ++y) {
    for (int x = 0; x < size; ++x) {
      for (const auto& [nx, ny] : {std::pair{x + 1, y}, std::pair{x, y + 1}}) {
        if (nx >= size || ny >= size) {
          continue;
        }
        bool jump = false;
        for (const RgbaImage& n : normals) {
          for (int c = 0; c < 3; ++c) {
            jump = jump || std::abs(int{n.pixels[4 * at(x, y) + c]} - int{n.pixels[4 * at(nx, ny) + c]}) > kJump;
          }
        }
        if (jump) {
          edge[at(x, y)] = edge[at(nx, ny)] = 1;
        }
      }
    }
  }
  for (int y = 0; y < size; ++y) {
    for (int x = 0; x < size; ++x) {
      for (int dy = -margin; dy <= margin && mask[at(x, y)] != 0; ++dy) {
        for (int dx = -margin; dx <= margin; ++dx) {
          const int ex = x + dx, ey = y + dy;
          if (ex >= 0 && ey >= 0 && ex < size && ey < size && edge[at(ex, ey)] != 0) {
            mask[at(x, y)] = 0;
            break;
          }
        }
      }
    }
  }
}

}  // namespace

StarterCases renderStarterCases(const Exercise& exercise, const std::filesystem::path& folder, MeshLibrary& library,
                                std::vector<ExportMesh>& meshes, int size) {
  StarterCases out;
  std::string error;
  // The shaders `lightlab grade` draws the reference with.
  const std::unique_ptr<SceneRenderer> renderer = SceneRenderer::create(ShaderFileSource::fromEnvironment(), &error);
  if (!renderer) {
    out.errors.push_back("the shipped shaders do not build: " + error);
    return out;
  }
  for (std::size_t k = 0; k < exercise.cases.size(); ++k) {
    const ExerciseCase& ec = exercise.cases[k];
    const std::string where = "cases[" + std::to_string(k) + "]: ";
    StarterCase sc{ec.name, ec.hint, ec.scene, {}, {}, {}};
    sc.scene.camera = effectiveCamera(ec.scene, library, folder, 1.0f);
    sc.scene.camera.frame = false;
    ExportMeshes own = collectExportMeshes(sc.scene, library, folder);
    for (const std::string& e : own.errors) {
      out.errors.push_back(where + e);
    }
    for (const std::size_t m : own.objectMeshes) {
      const ExportMesh& mesh = own.meshes[m];
      auto found = std::find_if(meshes.begin(), meshes.end(), [&](const ExportMesh& x) { return sameMesh(x, mesh); });
      if (found == meshes.end()) {
        meshes.push_back(mesh);
        found = meshes.end() - 1;
      }
      sc.objectMeshes.push_back(static_cast<std::size_t>(found - meshes.begin()));
    }
    RenderReport drawn;
    const auto coverage =
        renderOffscreen(*renderer, coverageScene(sc.scene), library, folder, size, size, {}, &drawn, &error);
    const auto reference = coverage && drawn.problems.empty()
                               ? renderOffscreen(*renderer, sc.scene, library, folder, size, size, {}, &drawn, &error)
                               : std::nullopt;
    if (!reference || !drawn.problems.empty()) {
      out.errors.push_back(where + (drawn.problems.empty() ? error : drawn.problems.front()));
      continue;
    }
    sc.mask = interiorMask(*coverage, kGradeSilhouetteMargin);
    std::vector<RgbaImage> normals;
    for (const float sign : {1.0f, -1.0f}) {
      auto n = renderOffscreen(*renderer, normalScene(sc.scene, sign), library, folder, size, size, {}, &drawn, &error);
      if (!n) {
        break;
      }
      normals.push_back(std::move(*n));
    }
    if (normals.size() != 2) {
      out.errors.push_back(where + error);
      continue;
    }
    leaveOutFaceEdges(sc.mask, normals, size, kGradeSilhouetteMargin);
    if (std::count(sc.mask.begin(), sc.mask.end(), 1) == 0) {
      out.errors.push_back(where + "its scene shows no object to compare at " + std::to_string(size) + "×" +
                           std::to_string(size));
      continue;
    }
    sc.reference = reference->pixels;
    out.cases.push_back(std::move(sc));
  }
  return out;
}

std::optional<StarterInput> starterInputFor(const Exercise& exercise, const std::string& input, MeshLibrary& library,
                                            std::vector<ExportMesh>& meshes, std::vector<std::string>* errors) {
  const bool builtin = input.starts_with(kBuiltinPrefix);
  std::error_code ec;
  const std::filesystem::path folder =
      builtin ? std::filesystem::current_path(ec) : std::filesystem::path(input).parent_path();
  StarterCases cases = renderStarterCases(exercise, folder, library, meshes);
  if (!cases.ok()) {
    for (const std::string& e : cases.errors) {
      errors->push_back(input + ": " + e);
    }
    return std::nullopt;
  }
  return StarterInput{exercise, builtin ? input : std::filesystem::path(input).filename().string(),
                      std::move(cases.cases), kStarterImageSize};
}

}  // namespace lightlab
