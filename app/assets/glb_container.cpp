#include "assets/glb_container.hpp"

#include "assets/checked_math.hpp"

#include <cstring>

namespace lightlab::assets {

namespace {

constexpr std::uint32_t kChunkJson = 0x4E4F534A;  // "JSON"
constexpr std::uint32_t kChunkBin = 0x004E4942;   // "BIN\0"

std::uint32_t readU32(std::span<const std::uint8_t> bytes, std::size_t at) {
  // GLB is little-endian; assemble byte by byte so the host's order does not matter.
  return static_cast<std::uint32_t>(bytes[at]) | (static_cast<std::uint32_t>(bytes[at + 1]) << 8) |
         (static_cast<std::uint32_t>(bytes[at + 2]) << 16) | (static_cast<std::uint32_t>(bytes[at + 3]) << 24);
}

}  // namespace

bool hasGlbMagic(std::span<const std::uint8_t> bytes) {
  return bytes.size() >= 4 && std::memcmp(bytes.data(), "glTF", 4) == 0;
}

GlbParseResult parseGlb(std::span<const std::uint8_t> bytes) {
  GlbParseResult result;
  const std::uint64_t size = bytes.size();
  if (size < 12) {
    result.error = "GLB header: the file has " + std::to_string(size) + " bytes, a GLB header needs 12";
    return result;
  }
  if (!hasGlbMagic(bytes)) {
    result.error = "GLB header: wrong magic (expected \"glTF\")";
    return result;
  }
  const std::uint32_t version = readU32(bytes, 4);
  if (version != 2) {
    result.error = "GLB header: version " + std::to_string(version) + ", only version 2 is supported";
    return result;
  }
  const std::uint32_t length = readU32(bytes, 8);
  if (length != size) {
    result.error = "GLB header: declared length " + std::to_string(length) + " bytes, the file has " +
                   std::to_string(size) + " bytes";
    return result;
  }

  std::uint64_t at = 12;
  int index = 0;
  bool haveJson = false;
  while (at < size) {
    const std::string where = "GLB chunk " + std::to_string(index) + " at byte " + std::to_string(at);
    if (!rangeFits(at, 8, size)) {
      result.error = where + ": chunk header is truncated (" + std::to_string(size - at) + " of 8 bytes)";
      return result;
    }
    const std::uint32_t chunkLength = readU32(bytes, static_cast<std::size_t>(at));
    const std::uint32_t chunkType = readU32(bytes, static_cast<std::size_t>(at + 4));
    const std::uint64_t dataStart = at + 8;
    if (!rangeFits(dataStart, chunkLength, size)) {
      result.error = where + ": chunk length " + std::to_string(chunkLength) + " reaches past the end of the file (" +
                     std::to_string(size - dataStart) + " bytes left)";
      return result;
    }
    if (chunkLength % 4 != 0) {
      result.chunks.notices.push_back(where + ": chunk length " + std::to_string(chunkLength) +
                                      " is not a multiple of 4 (loaded anyway)");
    }
    const auto data = bytes.subspan(static_cast<std::size_t>(dataStart), chunkLength);
    if (index == 0) {
      if (chunkType != kChunkJson) {
        result.error = where + ": the first chunk must be JSON";
        return result;
      }
      result.chunks.json = data;
      haveJson = true;
    } else if (chunkType == kChunkJson) {
      result.error = where + ": a second JSON chunk";
      return result;
    } else if (chunkType == kChunkBin) {
      if (result.chunks.hasBin) {
        result.error = where + ": a second BIN chunk";
        return result;
      }
      if (index != 1) {
        result.error = where + ": the BIN chunk must directly follow the JSON chunk";
        return result;
      }
      result.chunks.bin = data;
      result.chunks.hasBin = true;
    } else {
      result.chunks.notices.push_back(where + ": unknown chunk type skipped");
    }
    at = dataStart + chunkLength;
    ++index;
  }
  if (!haveJson) {
    result.error = "GLB: no JSON chunk";
    return result;
  }
  if (result.chunks.json.empty()) {
    result.error = "GLB chunk 0: the JSON chunk is empty";
  }
  return result;
}

}  // namespace lightlab::assets
