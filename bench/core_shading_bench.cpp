// Throughput of core's CPU equation: points shaded per second, Phong and
// Blinn-Phong, 1 and 8 lights. This is the path the probe read-out and the
// agreement tests' reference use.
#include "lightlab/scene.hpp"
#include "lightlab/shading.hpp"

#include <benchmark/benchmark.h>

#include <random>
#include <vector>

namespace {

using namespace lightlab;

struct Points {
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;
};

const Points& points() {
  static const Points p = [] {
    Points out;
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    for (int i = 0; i < 4096; ++i) {
      const glm::vec3 n = safeNormalize({u(rng), u(rng), u(rng)});
      out.positions.push_back(n);
      out.normals.push_back(n);
    }
    return out;
  }();
  return p;
}

void shadePoints(benchmark::State& state, LightingModel model) {
  const auto lightCount = static_cast<std::size_t>(state.range(0));
  std::vector<Light> lights(lightCount);
  for (std::size_t i = 0; i < lightCount; ++i) {
    lights[i].position = glm::vec3(3.0f * static_cast<float>(i) - 4.0f, 3.0f, 4.0f);
    lights[i].attenuation = {1.0f, 0.05f, 0.01f};
  }
  Material material;
  ShadingInputs in;
  in.model = model;
  in.material = &material;
  in.lights = lights;
  in.eye = {0.0f, 1.0f, 6.0f};
  const Points& p = points();
  for (auto _ : state) {
    glm::vec3 sum(0.0f);
    for (std::size_t i = 0; i < p.positions.size(); ++i) {
      sum += shadeColour(in, p.positions[i], p.normals[i]);
    }
    benchmark::DoNotOptimize(sum);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) *
                          static_cast<std::int64_t>(p.positions.size()));
}

void BM_ShadePhong(benchmark::State& state) {
  shadePoints(state, LightingModel::Phong);
}
void BM_ShadeBlinnPhong(benchmark::State& state) {
  shadePoints(state, LightingModel::BlinnPhong);
}

BENCHMARK(BM_ShadePhong)->Arg(1)->Arg(8);
BENCHMARK(BM_ShadeBlinnPhong)->Arg(1)->Arg(8);

}  // namespace

BENCHMARK_MAIN();
