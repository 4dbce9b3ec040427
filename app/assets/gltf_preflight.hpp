#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace lightlab::assets {

/// What the pre-flight check needs to know besides the JSON text.
struct PreflightInput {
  std::string_view json;                ///< the whole .gltf, or the GLB's JSON chunk
  bool binary = false;                  ///< from a .glb: buffer 0 may live in the BIN chunk
  std::uint64_t binChunkSize = 0;       ///< bytes in the BIN chunk (0 when absent)
  std::filesystem::path folder;         ///< the model's folder; external files must lie inside it
  bool allowExternalFiles = true;       ///< false: every external URI is refused (fuzzing, memory loads)
  std::uint64_t maxBufferBytes = 0;     ///< largest byteLength accepted for one buffer
  std::uint64_t maxImageFileBytes = 0;  ///< largest external image file read
  int maxJsonDepth = 64;                ///< deeper nesting is refused (tinygltf recurses on it)
};

struct PreflightResult {
  std::string error;  ///< "buffers[1]: ..." etc.; empty when the file may be handed to tinygltf
  std::vector<std::string> notices;
  /// External files tinygltf may read, by lexically normal absolute path, with
  /// the most bytes that may be read from each (a buffer's byteLength, or the
  /// image limit). Nothing outside this map is ever opened.
  std::map<std::string, std::uint64_t> allowedFiles;
  bool ok() const { return error.empty(); }
};

/// Parses the JSON with nlohmann::json (depth-limited) and checks, before
/// tinygltf allocates or reads anything, everything tinygltf itself would read
/// bytes for: buffers (byteLength an integer ≥ 1 within the limit and no
/// larger than what backs it: the data URI's decoded size, the BIN chunk, the
/// external file's size on disk), buffer views (inside their buffer, legal
/// byteStride), images (a buffer view that exists, or a URI), and that every
/// URI is a well-formed base64 data URI or a relative path inside `folder`.
/// Also: the asset version is 2.x and no unsupported extension is required.
PreflightResult preflightGltfJson(const PreflightInput& input);

}  // namespace lightlab::assets
