#include "assets/accessor_reader.hpp"

#include "assets/checked_math.hpp"

#include <algorithm>
#include <cstring>
#include <span>

namespace lightlab::assets {

namespace {

int componentSize(int componentType) {
  switch (componentType) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return 1;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return 2;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
    case TINYGLTF_COMPONENT_TYPE_FLOAT: return 4;
    default: return 0;  // INT and DOUBLE are not glTF 2.0 component types
  }
}

int componentCount(int type) {
  switch (type) {
    case TINYGLTF_TYPE_SCALAR: return 1;
    case TINYGLTF_TYPE_VEC2: return 2;
    case TINYGLTF_TYPE_VEC3: return 3;
    case TINYGLTF_TYPE_VEC4:
    case TINYGLTF_TYPE_MAT2: return 4;
    case TINYGLTF_TYPE_MAT3: return 9;
    case TINYGLTF_TYPE_MAT4: return 16;
    default: return 0;
  }
}

float decodeComponent(const std::uint8_t* p, int componentType, bool normalized) {
  switch (componentType) {
    case TINYGLTF_COMPONENT_TYPE_FLOAT: {
      float f;
      std::memcpy(&f, p, 4);
      return f;
    }
    case TINYGLTF_COMPONENT_TYPE_BYTE: {
      std::int8_t v;
      std::memcpy(&v, p, 1);
      return normalized ? std::max(static_cast<float>(v) / 127.0f, -1.0f) : static_cast<float>(v);
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: {
      const std::uint8_t v = *p;
      return normalized ? static_cast<float>(v) / 255.0f : static_cast<float>(v);
    }
    case TINYGLTF_COMPONENT_TYPE_SHORT: {
      std::int16_t v;
      std::memcpy(&v, p, 2);
      return normalized ? std::max(static_cast<float>(v) / 32767.0f, -1.0f) : static_cast<float>(v);
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
      std::uint16_t v;
      std::memcpy(&v, p, 2);
      return normalized ? static_cast<float>(v) / 65535.0f : static_cast<float>(v);
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: {
      std::uint32_t v;
      std::memcpy(&v, p, 4);
      return normalized ? static_cast<float>(static_cast<double>(v) / 4294967295.0) : static_cast<float>(v);
    }
    default: return 0.0f;
  }
}

std::uint32_t decodeIndex(const std::uint8_t* p, int componentType) {
  switch (componentType) {
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return *p;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
      std::uint16_t v;
      std::memcpy(&v, p, 2);
      return v;
    }
    default: {
      std::uint32_t v;
      std::memcpy(&v, p, 4);
      return v;
    }
  }
}

/// `count` elements of `elementSize` bytes, `stride` apart, starting
/// `byteOffset` bytes into buffer view `viewIndex`: checked and returned as
/// a span over exactly the bytes they cover.
struct Elements {
  std::span<const std::uint8_t> bytes;
  std::uint64_t stride = 0;
};

std::string locateElements(const tinygltf::Model& model, const std::string& where, int viewIndex,
                           std::uint64_t byteOffset, std::uint64_t count, std::uint64_t elementSize, bool allowStride,
                           Elements& out) {
  if (viewIndex < 0 || static_cast<std::size_t>(viewIndex) >= model.bufferViews.size()) {
    return where + ": bufferView " + std::to_string(viewIndex) + " does not exist (" +
           std::to_string(model.bufferViews.size()) + " buffer views)";
  }
  const tinygltf::BufferView& view = model.bufferViews[static_cast<std::size_t>(viewIndex)];
  const std::string viewName = "bufferView " + std::to_string(viewIndex);
  if (view.buffer < 0 || static_cast<std::size_t>(view.buffer) >= model.buffers.size()) {
    return where + ": " + viewName + " refers to buffer " + std::to_string(view.buffer) + ", which does not exist";
  }
  const std::vector<unsigned char>& data = model.buffers[static_cast<std::size_t>(view.buffer)].data;
  if (!rangeFits(view.byteOffset, view.byteLength, data.size())) {
    const auto end = checkedAdd(view.byteOffset, view.byteLength);
    return where + ": " + viewName + " range " + std::to_string(view.byteOffset) + ".." +
           (end ? std::to_string(*end) : std::string("overflow")) + " is past the end of buffer " +
           std::to_string(view.buffer) + " (" + std::to_string(data.size()) + " bytes)";
  }
  std::uint64_t stride = elementSize;
  if (allowStride && view.byteStride != 0) {
    if (view.byteStride < elementSize) {
      return where + ": " + viewName + " byteStride " + std::to_string(view.byteStride) +
             " is smaller than one element (" + std::to_string(elementSize) + " bytes)";
    }
    if (view.byteStride > 252 || view.byteStride % 4 != 0) {
      return where + ": " + viewName + " byteStride " + std::to_string(view.byteStride) +
             " must be a multiple of 4 from 4 to 252";
    }
    stride = view.byteStride;
  }
  // The last element ends at byteOffset + stride·(count − 1) + elementSize.
  const auto span = checkedMul(stride, count - 1);
  const auto last = span ? checkedAdd(*span, elementSize) : std::nullopt;
  const auto end = last ? checkedAdd(byteOffset, *last) : std::nullopt;
  if (!end || *end > view.byteLength) {
    return where + ": " + std::to_string(count) + " elements of " + std::to_string(elementSize) + " bytes (stride " +
           std::to_string(stride) + ") from byte " + std::to_string(byteOffset) + " need " +
           (end ? std::to_string(*end) : std::string("more than 2^64")) + " bytes, " + viewName + " has " +
           std::to_string(view.byteLength);
  }
  out.bytes = std::span<const std::uint8_t>(data.data() + view.byteOffset + byteOffset,
                                            static_cast<std::size_t>(*end - byteOffset));
  out.stride = stride;
  return {};
}

struct Checked {
  const tinygltf::Accessor* accessor = nullptr;
  int components = 0;
  int compSize = 0;
  std::uint64_t elementSize = 0;
};

std::string checkAccessor(const tinygltf::Model& model, int index, std::uint64_t maxCount, const std::string& where,
                          Checked& out) {
  if (index < 0 || static_cast<std::size_t>(index) >= model.accessors.size()) {
    return "accessors[" + std::to_string(index) + "]: does not exist (" + std::to_string(model.accessors.size()) +
           " accessors)";
  }
  const tinygltf::Accessor& a = model.accessors[static_cast<std::size_t>(index)];
  out.accessor = &a;
  out.components = componentCount(a.type);
  out.compSize = componentSize(a.componentType);
  if (out.components == 0) {
    return where + ": unknown type";
  }
  if (out.compSize == 0) {
    return where + ": componentType " + std::to_string(a.componentType) + " is not a glTF 2.0 component type";
  }
  if (a.count < 1) {
    return where + ": count is 0, must be at least 1";
  }
  if (a.count > maxCount) {
    return where + ": count " + std::to_string(a.count) + " is more than the limit of " + std::to_string(maxCount);
  }
  out.elementSize = static_cast<std::uint64_t>(out.components) * static_cast<std::uint64_t>(out.compSize);
  return {};
}

/// Applies the sparse substitution of `a`: `apply(elementIndex, valueBytes)`.
template <typename Apply>
std::string forEachSparse(const tinygltf::Model& model, const tinygltf::Accessor& a, const std::string& where,
                          std::uint64_t elementSize, Apply apply) {
  const auto& sparse = a.sparse;
  if (sparse.count < 1 || static_cast<std::uint64_t>(sparse.count) > a.count) {
    return where + ": sparse.count " + std::to_string(sparse.count) + " must be from 1 to the accessor's count " +
           std::to_string(a.count);
  }
  const int indexSize = componentSize(sparse.indices.componentType);
  if (sparse.indices.componentType == TINYGLTF_COMPONENT_TYPE_BYTE ||
      sparse.indices.componentType == TINYGLTF_COMPONENT_TYPE_SHORT ||
      sparse.indices.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT || indexSize == 0) {
    return where + ": sparse.indices.componentType " + std::to_string(sparse.indices.componentType) +
           " must be an unsigned byte, short or int";
  }
  if (sparse.indices.byteOffset < 0 || sparse.values.byteOffset < 0) {
    return where + ": sparse byteOffset is negative";
  }
  const auto n = static_cast<std::uint64_t>(sparse.count);
  Elements indices;
  Elements values;
  std::string error = locateElements(model, where + ".sparse.indices", sparse.indices.bufferView,
                                     static_cast<std::uint64_t>(sparse.indices.byteOffset), n,
                                     static_cast<std::uint64_t>(indexSize), false, indices);
  if (error.empty()) {
    error = locateElements(model, where + ".sparse.values", sparse.values.bufferView,
                           static_cast<std::uint64_t>(sparse.values.byteOffset), n, elementSize, false, values);
  }
  if (!error.empty()) {
    return error;
  }
  std::uint64_t previous = 0;
  for (std::uint64_t i = 0; i < n; ++i) {
    const std::uint32_t target =
        decodeIndex(indices.bytes.data() + i * static_cast<std::uint64_t>(indexSize), sparse.indices.componentType);
    if (target >= a.count) {
      return where + ": sparse index " + std::to_string(target) + " (entry " + std::to_string(i) +
             ") is beyond the accessor's count " + std::to_string(a.count);
    }
    if (i > 0 && target <= previous) {
      return where + ": sparse indices must increase (entry " + std::to_string(i) + ")";
    }
    previous = target;
    apply(static_cast<std::size_t>(target), values.bytes.data() + i * elementSize);
  }
  return {};
}

}  // namespace

std::string accessorTypeName(int type) {
  switch (type) {
    case TINYGLTF_TYPE_SCALAR: return "SCALAR";
    case TINYGLTF_TYPE_VEC2: return "VEC2";
    case TINYGLTF_TYPE_VEC3: return "VEC3";
    case TINYGLTF_TYPE_VEC4: return "VEC4";
    case TINYGLTF_TYPE_MAT2: return "MAT2";
    case TINYGLTF_TYPE_MAT3: return "MAT3";
    case TINYGLTF_TYPE_MAT4: return "MAT4";
    default: return "type " + std::to_string(type);
  }
}

std::string readFloatAccessor(const tinygltf::Model& model, int index, int components, std::uint64_t maxCount,
                              std::vector<float>& out) {
  const std::string where = "accessors[" + std::to_string(index) + "]";
  Checked c;
  if (std::string error = checkAccessor(model, index, maxCount, where, c); !error.empty()) {
    return error;
  }
  const tinygltf::Accessor& a = *c.accessor;
  if (c.components != components || a.type == TINYGLTF_TYPE_MAT2) {
    return where + ": type " + accessorTypeName(a.type) + ", expected " +
           (components == 1 ? std::string("SCALAR") : "VEC" + std::to_string(components));
  }
  // Every range is checked before anything is allocated.
  Elements elements;
  if (a.bufferView >= 0) {
    if (std::string error =
            locateElements(model, where, a.bufferView, a.byteOffset, a.count, c.elementSize, true, elements);
        !error.empty()) {
      return error;
    }
  }
  const auto total = checkedMul(a.count, static_cast<std::uint64_t>(components));
  if (!total || *total > std::vector<float>().max_size()) {
    return where + ": count " + std::to_string(a.count) + " is too large";
  }
  out.assign(static_cast<std::size_t>(*total), 0.0f);
  const auto n = static_cast<std::size_t>(components);
  const auto compSize = static_cast<std::size_t>(c.compSize);
  if (a.bufferView >= 0) {
    for (std::size_t i = 0; i < a.count; ++i) {
      const std::uint8_t* element = elements.bytes.data() + i * elements.stride;
      for (std::size_t k = 0; k < n; ++k) {
        out[i * n + k] = decodeComponent(element + k * compSize, a.componentType, a.normalized);
      }
    }
  }
  // Without a bufferView the values start as zeros (glTF 2.0 §3.6.2.3).
  if (a.sparse.isSparse) {
    return forEachSparse(model, a, where, c.elementSize, [&](std::size_t target, const std::uint8_t* value) {
      for (std::size_t k = 0; k < n; ++k) {
        out[target * n + k] = decodeComponent(value + k * compSize, a.componentType, a.normalized);
      }
    });
  }
  return {};
}

std::string readIndexAccessor(const tinygltf::Model& model, int index, std::uint64_t maxCount,
                              std::vector<std::uint32_t>& out) {
  const std::string where = "accessors[" + std::to_string(index) + "]";
  Checked c;
  if (std::string error = checkAccessor(model, index, maxCount, where, c); !error.empty()) {
    return error;
  }
  const tinygltf::Accessor& a = *c.accessor;
  if (a.type != TINYGLTF_TYPE_SCALAR) {
    return where + ": indices must be SCALAR, not " + accessorTypeName(a.type);
  }
  if (a.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
      a.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
      a.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT) {
    return where + ": indices must be unsigned byte, short or int, not componentType " +
           std::to_string(a.componentType);
  }
  Elements elements;
  if (a.bufferView >= 0) {
    if (std::string error =
            locateElements(model, where, a.bufferView, a.byteOffset, a.count, c.elementSize, true, elements);
        !error.empty()) {
      return error;
    }
  }
  if (a.count > std::vector<std::uint32_t>().max_size()) {
    return where + ": count " + std::to_string(a.count) + " is too large";
  }
  out.assign(static_cast<std::size_t>(a.count), 0u);
  if (a.bufferView >= 0) {
    for (std::size_t i = 0; i < a.count; ++i) {
      out[i] = decodeIndex(elements.bytes.data() + i * elements.stride, a.componentType);
    }
  }
  if (a.sparse.isSparse) {
    return forEachSparse(model, a, where, c.elementSize, [&](std::size_t target, const std::uint8_t* value) {
      out[target] = decodeIndex(value, a.componentType);
    });
  }
  return {};
}

}  // namespace lightlab::assets
