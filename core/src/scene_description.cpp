#include "lightlab/scene_description.hpp"

#include "lightlab/raycast.hpp"
#include "lightlab/shading.hpp"
#include "lightlab/transform.hpp"

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <numbers>
#include <string_view>
#include <utility>

namespace lightlab {

namespace {

// The view is sampled with about 36 rows of rays (64 × 36 at 16:9): enough to
// place a highlight among nine directions and to count an object's pixels,
// and cheap enough for the web page's main thread after a drag settles.
// Measured as CPU time per call, -O2, on the 2-core development VM while
// other builds ran (best of 5 × 20 calls): the default scene 2.2 ms, the
// two-lights torus 3 ms, the ten-sphere sweep 8.5–11 ms (ten objects to bin
// and refine). Not yet measured in the browser, where WebAssembly is
// expected to be slower by a small factor. By perf, about a third is binning
// the triangles, a third the coarse pass, a third the refinement below.
constexpr int kRows = 36;
constexpr int kMaxColumns = 128;
// The grid is laid over a virtual viewport this many pixels per row, so its
// aspect is `aspect` to 1/3600 whatever the grid's integer size.
constexpr int kPixelsPerRow = 100;

// A small highlight covers only a few coarse samples (α 32 on the default
// sphere: about 4 of ~380; on a sweep sphere under one), too few to count.
// Around the peak the grid is sampled again kFine × kFine times per cell, in
// a window of cells big enough for what the coarse pass saw; at or above
// kCoarseSamplesEnough coarse samples the coarse count is used as it is.
constexpr int kFine = 4;
constexpr int kMaxWindowRadius = 5;
constexpr std::size_t kCoarseSamplesEnough = 24;

// A peak specular term under two 8-bit steps does not show on screen.
constexpr float kVisibleSpecular = 2.0f / 255.0f;
// Peak words: a peak at or above half of full scale reads "bright", one under
// 0.15 (the highlight is barely over the diffuse colour) "faint".
constexpr float kBrightPeak = 0.5f;
constexpr float kFaintPeak = 0.15f;
// Offsets from the centre, in half widths / half heights of the object's
// screen box: under kCentreRadius is "at the centre", over kEdgeRadius "near
// the edge".
constexpr float kCentreRadius = 0.2f;
constexpr float kEdgeRadius = 0.8f;

// Diffuse terms at or below this count as no diffuse light.
constexpr float kNoDiffuse = 1e-4f;

struct Grid {
  int cols = 1;
  int rows = 1;
  Viewport viewport;

  glm::vec2 toWindow(glm::vec2 g) const {
    return {g.x * static_cast<float>(viewport.width) / static_cast<float>(cols),
            g.y * static_cast<float>(viewport.height) / static_cast<float>(rows)};
  }
  bool contains(glm::vec2 g) const {
    return g.x >= 0.0f && g.y >= 0.0f && g.x < static_cast<float>(cols) && g.y < static_cast<float>(rows);
  }
  std::size_t cellOf(glm::vec2 g) const {
    const int x = std::clamp(static_cast<int>(std::floor(g.x)), 0, cols - 1);
    const int y = std::clamp(static_cast<int>(std::floor(g.y)), 0, rows - 1);
    return static_cast<std::size_t>(y) * static_cast<std::size_t>(cols) + static_cast<std::size_t>(x);
  }
};

Grid gridFor(float aspect) {
  if (!(aspect > 1e-3f) || !(aspect < 1e3f)) {
    aspect = std::isfinite(aspect) && aspect > 0.0f ? std::clamp(aspect, 1e-3f, 1e3f) : 1.0f;
  }
  Grid grid;
  grid.rows = kRows;
  grid.cols = std::max(1, static_cast<int>(std::lround(static_cast<float>(kRows) * aspect)));
  if (grid.cols > kMaxColumns) {
    grid.cols = kMaxColumns;
    grid.rows = std::max(1, static_cast<int>(std::lround(static_cast<float>(kMaxColumns) / aspect)));
  }
  grid.viewport.height = grid.rows * kPixelsPerRow;
  grid.viewport.width = std::max(1, static_cast<int>(std::lround(aspect * static_cast<float>(grid.viewport.height))));
  return grid;
}

// Triangle bins per grid cell, each side split in kBinsPerCell: the refining
// rays below are spaced a quarter cell apart, and a small object (a sweep
// sphere is 7 cells across) would otherwise put hundreds of triangles in
// every bin.
constexpr int kBinsPerCell = 4;
// Projected bounds are exact for a triangle in front of the eye; this margin
// (in bins) only absorbs rounding between the projection and the ray.
constexpr float kBinMargin = 0.02f;

// One object ready for casting: its triangles binned by the bins their
// projected bounds touch (compressed rows over the object's own rectangle of
// bins), so a ray tests only the few that can cover it.
struct PreparedObject {
  const TriangleMesh* mesh = nullptr;
  glm::mat4 model{1.0f};
  glm::mat4 inverse{1.0f};
  NormalMatrix normal;
  ShadingInputs inputs;
  int binX0 = 0, binY0 = 0, binCols = 0, binRows = 0;
  std::vector<std::uint32_t> binStart;  ///< binCols·binRows + 1 offsets into binTriangles
  std::vector<std::uint32_t> binTriangles;
  /// The screen box of all its vertices (grid coordinates), off-screen and
  /// hidden parts included; unknown when a vertex is at or behind the eye.
  glm::vec2 screenLo{std::numeric_limits<float>::max()};
  glm::vec2 screenHi{std::numeric_limits<float>::lowest()};
  bool screenBoxKnown = true;

  std::span<const std::uint32_t> trianglesAt(glm::vec2 g) const {
    const int x = static_cast<int>(std::floor(g.x * kBinsPerCell)) - binX0;
    const int y = static_cast<int>(std::floor(g.y * kBinsPerCell)) - binY0;
    if (x < 0 || y < 0 || x >= binCols || y >= binRows) {
      return {};
    }
    const std::size_t bin =
        static_cast<std::size_t>(y) * static_cast<std::size_t>(binCols) + static_cast<std::size_t>(x);
    return std::span(binTriangles).subspan(binStart[bin], binStart[bin + 1] - binStart[bin]);
  }
};

std::optional<PreparedObject> prepare(const Scene& scene, const SceneObject& object, const TriangleMesh* mesh,
                                      const Camera& camera, const Grid& grid) {
  if (mesh == nullptr) {
    return std::nullopt;
  }
  PreparedObject o;
  o.mesh = mesh;
  o.model = object.modelMatrix();
  const auto inverse = inverseOf(o.model);
  const auto normal = normalMatrixOf(o.model);
  if (!inverse || !normal) {
    return std::nullopt;
  }
  o.inverse = *inverse;
  o.normal = *normal;
  o.inputs = shadingInputsFor(scene, object);
  o.inputs.eye = camera.eye;

  const glm::mat4 clipFromObject = projectionMatrix(camera, grid.viewport.aspect()) * viewMatrix(camera) * o.model;
  const auto toGrid = [&](const glm::vec4& clip) {
    const glm::vec2 ndc = glm::vec2(clip) / clip.w;
    return glm::vec2((ndc.x + 1.0f) * 0.5f * static_cast<float>(grid.cols),
                     (1.0f - ndc.y) * 0.5f * static_cast<float>(grid.rows));
  };
  const int allCols = grid.cols * kBinsPerCell, allRows = grid.rows * kBinsPerCell;
  struct BinRange {
    int x0, y0, x1, y1;
  };
  // Each vertex projected once, in bins; NaN for one at or behind the eye,
  // whose projection says nothing about where its triangles are.
  std::vector<glm::vec2> projected(mesh->positions.size());
  for (std::size_t v = 0; v < projected.size(); ++v) {
    const glm::vec4 clip = clipFromObject * glm::vec4(mesh->positions[v], 1.0f);
    if (clip.w > 1e-6f) {
      const glm::vec2 g = toGrid(clip);
      o.screenLo = glm::min(o.screenLo, g);
      o.screenHi = glm::max(o.screenHi, g);
      projected[v] = g * static_cast<float>(kBinsPerCell);
    } else {
      o.screenBoxKnown = false;
      projected[v] = glm::vec2(std::numeric_limits<float>::quiet_NaN());
    }
  }
  o.screenBoxKnown = o.screenBoxKnown && o.screenLo.x <= o.screenHi.x && o.screenLo.y <= o.screenHi.y;
  std::vector<BinRange> ranges(mesh->triangleCount(), BinRange{0, 0, -1, -1});
  BinRange box{allCols, allRows, -1, -1};
  for (std::uint32_t t = 0; t < mesh->triangleCount(); ++t) {
    glm::vec2 lo(std::numeric_limits<float>::max()), hi(std::numeric_limits<float>::lowest());
    bool everywhere = false;
    for (std::uint32_t k = 0; k < 3; ++k) {
      const glm::vec2 b = projected[mesh->indices[3 * t + k]];
      everywhere = everywhere || std::isnan(b.x);
      lo = glm::min(lo, b);
      hi = glm::max(hi, b);
    }
    BinRange r{0, 0, allCols - 1, allRows - 1};
    if (!everywhere) {
      if (!(hi.x >= 0.0f && hi.y >= 0.0f && lo.x < static_cast<float>(allCols) && lo.y < static_cast<float>(allRows))) {
        continue;  // entirely outside the view (or not finite)
      }
      r = {std::max(0, static_cast<int>(std::floor(lo.x - kBinMargin))),
           std::max(0, static_cast<int>(std::floor(lo.y - kBinMargin))),
           std::min(allCols - 1, static_cast<int>(std::floor(hi.x + kBinMargin))),
           std::min(allRows - 1, static_cast<int>(std::floor(hi.y + kBinMargin)))};
    }
    ranges[t] = r;
    box = {std::min(box.x0, r.x0), std::min(box.y0, r.y0), std::max(box.x1, r.x1), std::max(box.y1, r.y1)};
  }
  if (box.x1 >= box.x0 && box.y1 >= box.y0) {
    o.binX0 = box.x0;
    o.binY0 = box.y0;
    o.binCols = box.x1 - box.x0 + 1;
    o.binRows = box.y1 - box.y0 + 1;
  }
  const auto binIndex = [&](int x, int y) {
    return static_cast<std::size_t>(y - o.binY0) * static_cast<std::size_t>(o.binCols) +
           static_cast<std::size_t>(x - o.binX0);
  };
  o.binStart.assign(static_cast<std::size_t>(o.binCols) * static_cast<std::size_t>(o.binRows) + 1, 0);
  for (const BinRange& r : ranges) {
    for (int y = r.y0; y <= r.y1; ++y) {
      for (int x = r.x0; x <= r.x1; ++x) {
        ++o.binStart[binIndex(x, y) + 1];
      }
    }
  }
  for (std::size_t i = 1; i < o.binStart.size(); ++i) {
    o.binStart[i] += o.binStart[i - 1];
  }
  o.binTriangles.resize(o.binStart.back());
  std::vector<std::uint32_t> next(o.binStart.begin(), o.binStart.end() - 1);
  for (std::uint32_t t = 0; t < ranges.size(); ++t) {
    const BinRange& r = ranges[t];
    for (int y = r.y0; y <= r.y1; ++y) {
      for (int x = r.x0; x <= r.x1; ++x) {
        o.binTriangles[next[binIndex(x, y)]++] = t;
      }
    }
  }
  return o;
}

struct Hit {
  int object = -1;
  MeshHit mesh;
};

Hit castAt(const std::vector<std::optional<PreparedObject>>& objects, const Camera& camera, const Grid& grid,
           glm::vec2 g) {
  const Ray ray = rayThroughPixel(camera, grid.viewport, grid.toWindow(g));
  Hit best;
  for (std::size_t i = 0; i < objects.size(); ++i) {
    if (!objects[i]) {
      continue;
    }
    const PreparedObject& o = *objects[i];
    const std::span<const std::uint32_t> candidates = o.trianglesAt(g);
    if (candidates.empty()) {
      continue;
    }
    if (auto hit = intersect(ray, *o.mesh, o.inverse, candidates); hit && (best.object < 0 || hit->t < best.mesh.t)) {
      best.object = static_cast<int>(i);
      best.mesh = *hit;
    }
  }
  return best;
}

float maxChannel(const glm::vec3& c) {
  return std::max(c.x, std::max(c.y, c.z));
}

// What the equation gives at a hit, per light: the specular term (its largest
// channel) and whether any diffuse light arrives. Per vertex, the terms of the
// triangle's three vertices are interpolated, as the vertex shader's outputs are.
struct Terms {
  std::array<float, kMaxLights> specular{};
  bool diffuse = false;
};

Terms termsAt(const PreparedObject& o, const MeshHit& hit, ShadingMode shading) {
  Terms terms;
  const auto add = [&](const ShadingResult& r, float weight) {
    for (std::size_t i = 0; i < r.lightCount; ++i) {
      terms.specular[i] += weight * maxChannel(r.lights[i].specular);
      terms.diffuse = terms.diffuse || weight * maxChannel(r.lights[i].diffuse) > kNoDiffuse;
    }
  };
  if (shading == ShadingMode::Fragment) {
    const glm::vec3 p(o.model * glm::vec4(hit.objectPosition, 1.0f));
    add(shade(o.inputs, p, o.normal.apply(hit.objectNormal)), 1.0f);
  } else {
    for (std::uint32_t k = 0; k < 3; ++k) {
      const std::uint32_t v = o.mesh->indices[3 * hit.triangle + k];
      const glm::vec3 p(o.model * glm::vec4(o.mesh->positions[v], 1.0f));
      add(shade(o.inputs, p, o.normal.apply(o.mesh->normals[v])), hit.barycentric[static_cast<int>(k)]);
    }
  }
  return terms;
}

// What the sampling found for one object.
struct Sampled {
  std::size_t visible = 0;
  bool diffuse = false;
  float peak = 0.0f;
  std::size_t peakLight = 0;
  glm::vec2 peakAt{0.0f};
  glm::vec2 lo{std::numeric_limits<float>::max()};  ///< bounds of the visible samples' positions
  glm::vec2 hi{std::numeric_limits<float>::lowest()};
};

// The area (in coarse cells) where light `light`'s specular term on object
// `index` is at least `threshold`, from the coarse samples.
float coarseArea(const std::vector<Hit>& hits, const std::vector<Terms>& terms, int index, std::size_t light,
                 float threshold) {
  std::size_t count = 0;
  for (std::size_t s = 0; s < hits.size(); ++s) {
    if (hits[s].object == index && terms[s].specular[light] >= threshold) {
      ++count;
    }
  }
  return static_cast<float>(count);
}

// Refines the peak and measures the half-peak area around it on a finer grid.
// Returns the area in coarse cells; updates `sampled`'s peak and its place.
float refinedArea(const Scene& scene, const std::vector<std::optional<PreparedObject>>& objects, const Camera& camera,
                  const Grid& grid, const std::vector<Hit>& hits, const std::vector<Terms>& terms, int index,
                  Sampled& sampled) {
  const std::size_t light = sampled.peakLight;
  const PreparedObject& o = *objects[static_cast<std::size_t>(index)];
  const auto specularAt = [&](glm::vec2 g) -> std::optional<float> {
    if (!grid.contains(g) || o.trianglesAt(g).empty()) {
      return std::nullopt;
    }
    const Hit hit = castAt(objects, camera, grid, g);
    if (hit.object != index) {
      return std::nullopt;
    }
    return termsAt(o, hit.mesh, scene.lighting.shading).specular[light];
  };

  // The window: values of the fine samples (-1 where another object or
  // nothing is seen), skipped when the coarse samples already count enough.
  const float coarseCount = coarseArea(hits, terms, index, light, 0.5f * sampled.peak);
  // Enough coarse samples to count, or so many of the object's that it is
  // large whatever a finer count says: no window.
  const bool windowed = coarseCount < static_cast<float>(kCoarseSamplesEnough) &&
                        coarseCount < 2.0f * kLargeHighlightFraction * static_cast<float>(sampled.visible);
  const int radius =
      std::min(kMaxWindowRadius, static_cast<int>(std::ceil(std::sqrt(coarseCount / std::numbers::pi_v<float>))) + 1);
  const glm::vec2 origin(std::floor(sampled.peakAt.x) - static_cast<float>(radius),
                         std::floor(sampled.peakAt.y) - static_cast<float>(radius));
  const int side = windowed ? (2 * radius + 1) * kFine : 0;
  std::vector<float> values(static_cast<std::size_t>(side) * static_cast<std::size_t>(side), -1.0f);
  for (int fy = 0; fy < side; ++fy) {
    for (int fx = 0; fx < side; ++fx) {
      const glm::vec2 g =
          origin + (glm::vec2(static_cast<float>(fx), static_cast<float>(fy)) + 0.5f) / static_cast<float>(kFine);
      if (const auto s = specularAt(g)) {
        values[static_cast<std::size_t>(fy) * static_cast<std::size_t>(side) + static_cast<std::size_t>(fx)] = *s;
        if (*s > sampled.peak) {
          sampled.peak = *s;
          sampled.peakAt = g;
        }
      }
    }
  }

  // The peak itself, by a shrinking 3 × 3 search around the best sample: a
  // highlight of α 1000 on a sweep sphere is a few pixels wide, and neither
  // grid above need land on its top (the lobe has one top, so climbing finds it).
  float step = 1.0f / static_cast<float>(kFine);
  for (int level = 0; level < 8; ++level, step *= 0.5f) {
    const glm::vec2 centre = sampled.peakAt;
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        const glm::vec2 g = centre + step * glm::vec2(static_cast<float>(dx), static_cast<float>(dy));
        if (const auto s = specularAt(g); s && *s > sampled.peak) {
          sampled.peak = *s;
          sampled.peakAt = g;
        }
      }
    }
  }

  const float threshold = 0.5f * sampled.peak;
  if (!windowed) {
    return coarseArea(hits, terms, index, light, threshold);
  }
  std::size_t count = 0;
  bool touchesBorder = false;
  for (int fy = 0; fy < side; ++fy) {
    for (int fx = 0; fx < side; ++fx) {
      if (values[static_cast<std::size_t>(fy) * static_cast<std::size_t>(side) + static_cast<std::size_t>(fx)] >=
          threshold) {
        ++count;
        touchesBorder = touchesBorder || fx == 0 || fy == 0 || fx == side - 1 || fy == side - 1;
      }
    }
  }
  if (touchesBorder) {
    // The window is smaller than the highlight: the coarse samples count it
    // (against the refined peak).
    return coarseArea(hits, terms, index, light, threshold);
  }
  return static_cast<float>(count) / static_cast<float>(kFine * kFine);
}

ScreenDirection directionOf(glm::vec2 offset) {
  if (glm::length(offset) < kCentreRadius) {
    return ScreenDirection::Centre;
  }
  static constexpr ScreenDirection kSectors[] = {
      ScreenDirection::Right, ScreenDirection::UpRight,  ScreenDirection::Up,   ScreenDirection::UpLeft,
      ScreenDirection::Left,  ScreenDirection::DownLeft, ScreenDirection::Down, ScreenDirection::DownRight};
  const float sector = std::atan2(offset.y, offset.x) / (0.25f * std::numbers::pi_v<float>);
  const long index = ((std::lround(sector) % 8) + 8) % 8;
  return kSectors[index];
}

// The size thresholds. The half-peak area of a Phong highlight on a sphere,
// facing the viewer, is the cap of normals within half the half-peak angle θ
// of the peak (r turns twice as fast as n): cos θ = 0.5^(1/α), and its
// projected area over the disc's is sin²(θ/2) = (1 − 0.5^(1/α))/2. That is
// 0.083 at α 4, 0.042 at α 8, 0.021 at α 16, 0.011 at α 32, 0.0014 at α 256.
// kLargeHighlightFraction (0.025) lies at α ≈ 14 and kMediumHighlightFraction
// (0.014) at α ≈ 25, about a factor of two from α 8 and from α 32 either way
// in exponent, so α ≤ 10 reads large, α ≥ 32 small and α 16–20 medium; off
// the centre of the disc the cap is foreshortened and reads a little
// smaller, never larger.
HighlightSize sizeOf(float fraction) {
  if (fraction >= kLargeHighlightFraction) {
    return HighlightSize::Large;
  }
  return fraction >= kMediumHighlightFraction ? HighlightSize::Medium : HighlightSize::Small;
}

std::string_view directionWords(ScreenDirection d) {
  switch (d) {
    case ScreenDirection::Centre: return "at the centre";
    case ScreenDirection::Up: return "above centre";
    case ScreenDirection::UpRight: return "up and to the right of centre";
    case ScreenDirection::Right: return "right of centre";
    case ScreenDirection::DownRight: return "down and to the right of centre";
    case ScreenDirection::Down: return "below centre";
    case ScreenDirection::DownLeft: return "down and to the left of centre";
    case ScreenDirection::Left: return "left of centre";
    case ScreenDirection::UpLeft: return "up and to the left of centre";
  }
  return "at the centre";
}

std::string_view sizeWord(HighlightSize s) {
  switch (s) {
    case HighlightSize::Small: return "small";
    case HighlightSize::Medium: return "medium";
    case HighlightSize::Large: return "large";
  }
  return "small";
}

std::string shapeOf(const MeshSource& mesh) {
  if (const auto* builtin = std::get_if<BuiltinMesh>(&mesh)) {
    return builtinMeshName(*builtin);
  }
  const std::string& path = std::get<GltfMeshRef>(mesh).path;
  const std::size_t slash = path.find_last_of("/\\");
  std::string stem = slash == std::string::npos ? path : path.substr(slash + 1);
  if (const std::size_t dot = stem.find_last_of('.'); dot != std::string::npos && dot > 0) {
    stem.resize(dot);
  }
  return stem.empty() ? "glTF model" : "glTF model " + stem;
}

std::string pluralOf(const std::string& shape) {
  if (shape == "torus") {
    return "tori";
  }
  if (shape.starts_with("glTF model")) {
    return "glTF models" + shape.substr(std::string_view("glTF model").size());
  }
  return shape + "s";
}

std::string capitalised(std::string s) {
  if (!s.empty() && s[0] >= 'a' && s[0] <= 'z') {
    s[0] = static_cast<char>(s[0] - 'a' + 'A');
  }
  return s;
}

std::string vectorText(const glm::vec3& v) {
  return "(" + descriptionNumber(v.x) + ", " + descriptionNumber(v.y) + ", " + descriptionNumber(v.z) + ")";
}

std::string lightingWords(const LightingSettings& lighting) {
  std::string words = lighting.model == LightingModel::Phong ? "Phong" : "Blinn-Phong";
  if (lighting.shading == ShadingMode::Vertex) {
    words += " per vertex";  // per fragment is the default and goes unsaid
  }
  if (lighting.normalisation == SpecularNormalisation::Energy) {
    words += ", energy normalised";
  }
  return words;
}

std::string appearanceOf(const ObjectDescription& d, const Scene& scene) {
  if (!d.sampled) {
    return "";
  }
  if (d.visibleSamples == 0) {
    return "not in view";
  }
  if (d.highlight) {
    const HighlightDescription& h = *d.highlight;
    std::string text = "a ";
    text += sizeWord(h.size);
    if (h.peak >= kBrightPeak) {
      text += ", bright";
    } else if (h.peak < kFaintPeak) {
      text += ", faint";
    }
    text += " highlight ";
    if (scene.lights.size() > 1) {
      text += "from light " + std::to_string(h.light + 1) + " ";
    }
    text += directionWords(h.direction);
    if (h.nearEdge) {
      text += ", near the edge";
    }
    return text;
  }
  if (scene.lights.empty()) {
    return "unlit";
  }
  return d.diffuseLit ? "no visible highlight" : "no visible highlight, ambient light only";
}

std::string objectSentence(const ObjectDescription& d, const std::string& lighting) {
  std::string text = capitalised(d.colour + " " + d.shape);
  if (!lighting.empty()) {
    text += ", " + lighting;
  }
  text += ", α " + descriptionNumber(d.shininess);
  if (!d.appearance.empty()) {
    text += ": " + d.appearance;
  }
  return text;
}

// "and 7 more blue spheres, α 10 to 1000", or "and 5 more: 3 blue spheres, 2 red cubes".
std::string summaryOf(std::span<const ObjectDescription> rest) {
  std::vector<std::pair<std::string, std::size_t>> groups;  // "blue sphere", count, in order of first appearance
  float lo = rest.front().shininess, hi = lo;
  for (const ObjectDescription& d : rest) {
    const std::string key = d.colour + " " + d.shape;
    auto it = std::find_if(groups.begin(), groups.end(), [&](const auto& g) { return g.first == key; });
    if (it == groups.end()) {
      groups.emplace_back(key, 1);
    } else {
      ++it->second;
    }
    lo = std::min(lo, d.shininess);
    hi = std::max(hi, d.shininess);
  }
  const std::string alpha = descriptionNumber(lo) == descriptionNumber(hi)
                                ? descriptionNumber(lo)
                                : descriptionNumber(lo) + " to " + descriptionNumber(hi);
  const auto named = [&](const std::pair<std::string, std::size_t>& g) {
    if (g.second == 1) {
      return g.first;
    }
    const std::size_t space = g.first.find(' ');
    return g.first.substr(0, space + 1) + pluralOf(g.first.substr(space + 1));
  };
  std::string text = "and " + std::to_string(rest.size()) + " more";
  if (groups.size() == 1) {
    text += " " + named(groups.front());
  } else {
    text += ":";
    for (std::size_t i = 0; i < groups.size(); ++i) {
      text +=
          (i ? ", " : " ") + (groups[i].second == 1 ? "1 " : std::to_string(groups[i].second) + " ") + named(groups[i]);
    }
  }
  return text + ", α " + alpha;
}

}  // namespace

std::string descriptionNumber(float v) {
  if (!std::isfinite(v)) {
    return std::isnan(v) ? "not a number" : (v > 0 ? "infinity" : "minus infinity");
  }
  const double rounded = std::round(static_cast<double>(v) * 100.0) / 100.0;
  if (rounded == 0.0) {
    return "0";  // also what -0.004 rounds to: never "-0"
  }
  char text[64];
  std::snprintf(text, sizeof text, "%.2f", rounded);
  std::string s(text);
  while (s.back() == '0') {
    s.pop_back();
  }
  if (s.back() == '.') {
    s.pop_back();
  }
  return s;
}

std::string colourName(const glm::vec3& rgb) {
  const glm::vec3 c = glm::clamp(rgb, 0.0f, 1.0f);
  const float hi = maxChannel(c);
  const float lo = std::min(c.x, std::min(c.y, c.z));
  const float lightness = 0.5f * (hi + lo);
  const float chroma = hi - lo;
  const float denominator = 1.0f - std::abs(2.0f * lightness - 1.0f);
  const float saturation = denominator > 0.0f ? chroma / denominator : 0.0f;
  if (chroma < 0.1f || saturation < 0.2f) {
    return lightness < 0.15f ? "black" : (lightness > 0.85f ? "white" : "grey");
  }
  float hue = 0.0f;  // degrees, HSL's hexagon
  if (hi == c.x) {
    hue = 60.0f * std::fmod((c.y - c.z) / chroma + 6.0f, 6.0f);
  } else if (hi == c.y) {
    hue = 60.0f * ((c.z - c.x) / chroma + 2.0f);
  } else {
    hue = 60.0f * ((c.x - c.y) / chroma + 4.0f);
  }
  struct Named {
    float hue;
    const char* name;
  };
  static constexpr Named kPalette[] = {{0, "red"},    {30, "orange"}, {60, "yellow"},  {120, "green"},
                                       {180, "cyan"}, {230, "blue"},  {275, "purple"}, {320, "pink"}};
  const char* name = "red";
  float nearest = 360.0f;
  for (const Named& n : kPalette) {
    const float d = std::abs(hue - n.hue);
    const float around = std::min(d, 360.0f - d);
    if (around < nearest) {
      nearest = around;
      name = n.name;
    }
  }
  const std::string prefix = lightness < 0.2f ? "dark " : (lightness > 0.75f ? "light " : "");
  return prefix + name;
}

SceneDescription describeScene(const Scene& scene, float aspect) {
  std::array<std::optional<TriangleMesh>, 4> builtins;
  std::vector<const TriangleMesh*> meshes;
  Aabb bounds;
  for (const SceneObject& object : scene.objects) {
    const auto* kind = std::get_if<BuiltinMesh>(&object.mesh);
    if (kind == nullptr) {
      meshes.push_back(nullptr);
      continue;
    }
    auto& mesh = builtins[static_cast<std::size_t>(*kind)];
    if (!mesh) {
      mesh = makeBuiltinMesh(*kind);
    }
    meshes.push_back(&*mesh);
    bounds.include(mesh->bounds().transformed(object.modelMatrix()));
  }
  const Camera camera = scene.camera.frame ? framedOn(scene.camera, bounds, aspect) : scene.camera;
  return describeScene(scene, camera, aspect, meshes);
}

SceneDescription describeScene(const Scene& scene, const Camera& camera, float aspect,
                               std::span<const TriangleMesh* const> meshes) {
  const Grid grid = gridFor(aspect);
  std::vector<std::optional<PreparedObject>> prepared;
  prepared.reserve(scene.objects.size());
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    prepared.push_back(prepare(scene, scene.objects[i], i < meshes.size() ? meshes[i] : nullptr, camera, grid));
  }

  // The coarse pass: which object each ray meets first and the terms there.
  const std::size_t cells = static_cast<std::size_t>(grid.cols) * static_cast<std::size_t>(grid.rows);
  std::vector<Hit> hits(cells);
  std::vector<Terms> terms(cells);
  std::vector<Sampled> sampled(scene.objects.size());
  for (int y = 0; y < grid.rows; ++y) {
    for (int x = 0; x < grid.cols; ++x) {
      const glm::vec2 g(static_cast<float>(x) + 0.5f, static_cast<float>(y) + 0.5f);
      const std::size_t s = grid.cellOf(g);
      hits[s] = castAt(prepared, camera, grid, g);
      if (hits[s].object < 0) {
        continue;
      }
      const auto index = static_cast<std::size_t>(hits[s].object);
      terms[s] = termsAt(*prepared[index], hits[s].mesh, scene.lighting.shading);
      Sampled& o = sampled[index];
      ++o.visible;
      o.lo = glm::min(o.lo, g);
      o.hi = glm::max(o.hi, g);
      o.diffuse = o.diffuse || terms[s].diffuse;
      for (std::size_t l = 0; l < std::min(scene.lights.size(), kMaxLights); ++l) {
        if (terms[s].specular[l] > o.peak) {
          o.peak = terms[s].specular[l];
          o.peakLight = l;
          o.peakAt = g;
        }
      }
    }
  }

  SceneDescription description;
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const SceneObject& object = scene.objects[i];
    ObjectDescription d;
    d.index = i;
    d.colour = colourName(object.material.kd);
    d.shape = shapeOf(object.mesh);
    d.shininess = object.material.shininess;
    d.sampled = prepared[i].has_value();
    Sampled& o = sampled[i];
    d.visibleSamples = o.visible;
    d.diffuseLit = o.diffuse;
    if (d.sampled && o.visible > 0 && o.peak > 0.0f) {
      const float area = refinedArea(scene, prepared, camera, grid, hits, terms, static_cast<int>(i), o);
      if (o.peak >= kVisibleSpecular) {
        HighlightDescription h;
        h.light = o.peakLight;
        h.peak = o.peak;
        h.areaFraction = area / static_cast<float>(o.visible);
        h.size = sizeOf(h.areaFraction);
        // Relative to the object's screen box (its vertices' projections, so
        // a sphere cut by the view's edge keeps its centre), in half widths
        // and half heights, so a wide plane's highlight a third of the way
        // right reads "right" as a sphere's does. With a vertex behind the
        // eye, the box of the samples that see it (each stands for a cell).
        const PreparedObject& po = *prepared[i];
        const glm::vec2 lo = po.screenBoxKnown ? po.screenLo : o.lo - 0.5f;
        const glm::vec2 hi = po.screenBoxKnown ? po.screenHi : o.hi + 0.5f;
        const glm::vec2 centre = 0.5f * (lo + hi);
        const glm::vec2 half = glm::max(0.5f * (hi - lo), glm::vec2(0.5f));
        h.offset = glm::vec2(o.peakAt.x - centre.x, centre.y - o.peakAt.y) / half;
        h.direction = directionOf(h.offset);
        h.nearEdge = glm::length(h.offset) > kEdgeRadius;
        d.highlight = h;
      }
    }
    d.appearance = appearanceOf(d, scene);
    description.objects.push_back(std::move(d));
  }

  for (std::size_t i = 0; i < scene.lights.size(); ++i) {
    const Light& light = scene.lights[i];
    LightDescription d;
    d.index = i;
    d.type = light.type;
    d.ambientOnly = maxChannel(light.diffuse) <= 0.0f && maxChannel(light.specular) <= 0.0f;
    d.text = "light " + std::to_string(i + 1) +
             (light.type == LightType::Point ? " at " + vectorText(light.position)
                                             : " from direction " + vectorText(light.direction));
    if (d.ambientOnly) {
      d.text += ", ambient only";
    }
    description.lights.push_back(std::move(d));
  }

  std::string lights;
  for (const LightDescription& l : description.lights) {
    lights += (lights.empty() ? "" : ", ") + l.text;
  }
  if (lights.empty()) {
    lights = "no lights";
  }

  const std::vector<ObjectDescription>& objects = description.objects;
  if (objects.empty()) {
    description.text = "No objects; " + lights;
  } else if (objects.size() == 1) {
    description.text = objectSentence(objects.front(), lightingWords(scene.lighting)) + "; " + lights;
  } else {
    std::string text = std::to_string(objects.size()) + " objects, " + lightingWords(scene.lighting) + ". ";
    const std::size_t listed = std::min(objects.size(), kDescribedObjects);
    for (std::size_t i = 0; i < listed; ++i) {
      text += objectSentence(objects[i], "") + ". ";
    }
    if (objects.size() > listed) {
      text += capitalised(summaryOf(std::span(objects).subspan(listed))) + ". ";
    }
    description.text = text + capitalised(lights);
  }
  return description;
}

}  // namespace lightlab
