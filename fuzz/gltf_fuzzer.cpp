// libFuzzer target over the glTF loader: any bytes, as .gltf or .glb, must
// give a result (model or error), never a crash, leak or sanitizer report.
// External files are refused, so the fuzzer reads nothing but its input.
#include "assets/gltf_loader.hpp"

#include <cstddef>
#include <cstdint>
#include <span>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  lightlab::GltfLoadOptions options;
  options.allowExternalFiles = false;
  // Keep one input's memory well below libFuzzer's 2 GB rss limit.
  options.maxVertices = 1'000'000;
  options.maxIndices = 3'000'000;
  options.maxFileBytes = 16u << 20;
  options.maxTextureSize = 1024;
  const std::span<const std::uint8_t> bytes(data, size);
  // The first byte picks the smoothing mode so both normal generators are covered.
  options.normals = size > 0 && (data[0] & 1) ? lightlab::NormalGeneration::Flat : lightlab::NormalGeneration::Smooth;
  (void)lightlab::loadGltfFromMemory(bytes, "fuzz.gltf", {}, options);
  return 0;
}
