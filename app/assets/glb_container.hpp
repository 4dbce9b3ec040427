#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace lightlab::assets {

/// The two chunks of a binary glTF (.glb) file, as views into the file's bytes.
struct GlbChunks {
  std::span<const std::uint8_t> json;
  std::span<const std::uint8_t> bin;  ///< empty when the file has no BIN chunk
  bool hasBin = false;
  std::vector<std::string> notices;  ///< defects that do not stop loading
};

struct GlbParseResult {
  GlbChunks chunks;
  std::string error;  ///< what is wrong and at which byte; empty on success
  bool ok() const { return error.empty(); }
};

/// True if `bytes` start with the GLB magic "glTF".
bool hasGlbMagic(std::span<const std::uint8_t> bytes);

/// Checks the 12-byte header (magic, version 2, total length equal to the
/// file's length) and walks the chunk headers: the first chunk must be JSON,
/// a BIN chunk may follow once, unknown chunk types are skipped; no chunk may
/// reach past the end. Reads nothing outside `bytes`.
GlbParseResult parseGlb(std::span<const std::uint8_t> bytes);

}  // namespace lightlab::assets
