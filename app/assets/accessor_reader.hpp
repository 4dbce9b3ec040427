#pragma once

#include <tiny_gltf.h>

#include <cstdint>
#include <string>
#include <vector>

namespace lightlab::assets {

/// Reads accessors of a tinygltf::Model without trusting anything tinygltf
/// parsed: every index is range-checked, every byte range is checked with
/// 64-bit overflow-checked arithmetic against the buffer's real size before a
/// byte is read, and sparse substitutions are checked the same way. Each
/// function returns an empty string on success, otherwise a message starting
/// with "accessors[i]: ".

/// A float attribute of `components` components per element (3 for VEC3),
/// from float or (normalized or not) integer components, sparse applied.
/// `out` gets count × components values. More than `maxCount` elements is an
/// error (the caller's memory budget).
std::string readFloatAccessor(const tinygltf::Model& model, int index, int components, std::uint64_t maxCount,
                              std::vector<float>& out);

/// A SCALAR index accessor of unsigned byte, short or int components.
std::string readIndexAccessor(const tinygltf::Model& model, int index, std::uint64_t maxCount,
                              std::vector<std::uint32_t>& out);

/// Name of a tinygltf accessor type ("VEC3"), for messages.
std::string accessorTypeName(int type);

}  // namespace lightlab::assets
