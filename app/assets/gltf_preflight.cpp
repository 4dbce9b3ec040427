#include "assets/gltf_preflight.hpp"

#include "assets/checked_math.hpp"
#include "assets/uri_policy.hpp"

#include <nlohmann/json.hpp>

#include <optional>
#include <stdexcept>
#include <system_error>

namespace lightlab::assets {

namespace {

using json = nlohmann::json;
namespace fs = std::filesystem;

// The byte offset where `text` nests arrays and objects deeper than
// `maxDepth`, or nullopt. A linear scan that skips strings: nlohmann's
// callback parser could check depth too, but its end_object scans the
// parent for discarded values, which is quadratic in an array of objects
// (100 000 nodes took seconds, and minutes under the sanitizers).
std::optional<std::size_t> tooDeepAt(std::string_view text, int maxDepth) {
  int depth = 0;
  bool inString = false;
  bool escaped = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (inString) {
      if (escaped) {
        escaped = false;
      } else if (c == '\\') {
        escaped = true;
      } else if (c == '"') {
        inString = false;
      }
    } else if (c == '"') {
      inString = true;
    } else if (c == '[' || c == '{') {
      if (++depth > maxDepth) {
        return i;
      }
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
  return std::nullopt;
}

std::string at(const char* collection, std::size_t i) {
  return std::string(collection) + "[" + std::to_string(i) + "]";
}

/// An optional non-negative integer property. Sets `error` when present but
/// not a non-negative integer.
std::optional<std::uint64_t> unsignedProperty(const json& o, const char* key, const std::string& where,
                                              std::string& error) {
  const auto it = o.find(key);
  if (it == o.end()) {
    return std::nullopt;
  }
  if (it->is_number_unsigned()) {
    return it->get<std::uint64_t>();
  }
  if (it->is_number_integer() && it->get<std::int64_t>() >= 0) {
    return static_cast<std::uint64_t>(it->get<std::int64_t>());
  }
  error = where + "." + key + ": expected a non-negative integer, got " + it->dump();
  return std::nullopt;
}

/// Checks a top-level collection: absent, or an array of objects.
bool checkCollection(const json& root, const char* key, std::string& error) {
  const auto it = root.find(key);
  if (it == root.end()) {
    return true;
  }
  if (!it->is_array()) {
    error = std::string(key) + ": expected an array";
    return false;
  }
  for (std::size_t i = 0; i < it->size(); ++i) {
    if (!(*it)[i].is_object()) {
      error = at(key, i) + ": expected an object";
      return false;
    }
  }
  return true;
}

const json& collection(const json& root, const char* key) {
  static const json kEmpty = json::array();
  const auto it = root.find(key);
  return it == root.end() ? kEmpty : *it;
}

bool supportedRequiredExtension(const std::string& name) {
  return name == "KHR_mesh_quantization" || name == "KHR_texture_transform" || name == "KHR_lights_punctual" ||
         name.rfind("KHR_materials_", 0) == 0;
}

struct Checker {
  const PreflightInput& in;
  PreflightResult& out;
  fs::path canonicalFolder;

  /// Resolves a relative URI against the model folder and registers it as
  /// readable (up to maxBytes). Returns the file's size on disk.
  std::optional<std::uint64_t> externalFile(const std::string& where, const std::string& uri, std::uint64_t maxBytes) {
    if (!in.allowExternalFiles) {
      out.error = where + ".uri: '" + uri + "' refers to an external file; this model may only embed its data";
      return std::nullopt;
    }
    std::string why;
    const auto relative = relativePathFromUri(uri, &why);
    if (!relative) {
      out.error = where + ".uri: " + why;
      return std::nullopt;
    }
    std::error_code ec;
    if (canonicalFolder.empty()) {
      canonicalFolder = fs::weakly_canonical(fs::absolute(in.folder, ec), ec);
      if (ec) {
        out.error = where + ".uri: the model's folder " + in.folder.string() + " cannot be resolved";
        return std::nullopt;
      }
    }
    const fs::path lexical = (fs::absolute(in.folder, ec) / *relative).lexically_normal();
    const fs::path real = fs::weakly_canonical(lexical, ec);
    const auto mismatch = std::mismatch(canonicalFolder.begin(), canonicalFolder.end(), real.begin(), real.end());
    if (ec || mismatch.first != canonicalFolder.end()) {
      out.error = where + ".uri: '" + uri + "' resolves outside the model's folder (a symbolic link?)";
      return std::nullopt;
    }
    if (!fs::is_regular_file(real, ec)) {
      out.error = where + ".uri: file '" + *relative + "' not found next to the model";
      return std::nullopt;
    }
    const std::uint64_t size = fs::file_size(real, ec);
    if (ec) {
      out.error = where + ".uri: cannot read the size of '" + *relative + "'";
      return std::nullopt;
    }
    // tinygltf joins base_dir and the decoded URI itself; both spellings map to the same entry.
    out.allowedFiles[lexical.string()] = maxBytes;
    return size;
  }

  bool buffers(const json& root, std::vector<std::uint64_t>& lengths) {
    const json& list = collection(root, "buffers");
    for (std::size_t i = 0; i < list.size(); ++i) {
      const json& b = list[i];
      const std::string where = at("buffers", i);
      const auto length = unsignedProperty(b, "byteLength", where, out.error);
      if (!out.error.empty()) {
        return false;
      }
      if (!length) {
        out.error = where + ": byteLength is missing";
        return false;
      }
      if (*length < 1) {
        out.error = where + ": byteLength is 0, must be at least 1";
        return false;
      }
      if (*length > in.maxBufferBytes) {
        out.error = where + ": byteLength " + std::to_string(*length) + " is larger than the limit of " +
                    std::to_string(in.maxBufferBytes) + " bytes";
        return false;
      }
      const auto uriIt = b.find("uri");
      if (uriIt == b.end()) {
        if (!(in.binary && i == 0)) {
          out.error = where + ": has no uri (only buffer 0 of a .glb may use the BIN chunk)";
          return false;
        }
        if (*length > in.binChunkSize) {
          out.error = where + ": byteLength " + std::to_string(*length) + " is larger than the GLB's BIN chunk (" +
                      std::to_string(in.binChunkSize) + " bytes)";
          return false;
        }
      } else {
        if (!uriIt->is_string()) {
          out.error = where + ".uri: expected a string";
          return false;
        }
        const std::string uri = uriIt->get<std::string>();
        if (isDataUri(uri)) {
          std::string why;
          const auto data = parseDataUri(uri, &why);
          if (!data) {
            out.error = where + ".uri: " + why;
            return false;
          }
          if (data->mimeType != "application/octet-stream" && data->mimeType != "application/gltf-buffer") {
            out.error = where + ".uri: data URI type '" + data->mimeType +
                        "' is not application/octet-stream or application/gltf-buffer";
            return false;
          }
          const std::uint64_t decoded = *base64DecodedSize(data->payload, nullptr);
          if (decoded != *length) {
            out.error = where + ": the data URI holds " + std::to_string(decoded) + " bytes, byteLength says " +
                        std::to_string(*length);
            return false;
          }
        } else {
          const auto size = externalFile(where, uri, *length);
          if (!size) {
            return false;
          }
          if (*size < *length) {
            out.error = where + ": file '" + uri + "' has " + std::to_string(*size) + " bytes, byteLength says " +
                        std::to_string(*length);
            return false;
          }
        }
      }
      lengths.push_back(*length);
    }
    return true;
  }

  bool bufferViews(const json& root, const std::vector<std::uint64_t>& bufferLengths) {
    const json& list = collection(root, "bufferViews");
    for (std::size_t i = 0; i < list.size(); ++i) {
      const json& v = list[i];
      const std::string where = at("bufferViews", i);
      const auto buffer = unsignedProperty(v, "buffer", where, out.error);
      const auto offset = unsignedProperty(v, "byteOffset", where, out.error);
      const auto length = unsignedProperty(v, "byteLength", where, out.error);
      const auto stride = unsignedProperty(v, "byteStride", where, out.error);
      if (!out.error.empty()) {
        return false;
      }
      if (!buffer || *buffer >= bufferLengths.size()) {
        out.error = where + ": buffer " + (buffer ? std::to_string(*buffer) : std::string("(missing)")) +
                    " does not exist (" + std::to_string(bufferLengths.size()) + " buffers)";
        return false;
      }
      if (!length || *length < 1) {
        out.error = where + ": byteLength must be at least 1";
        return false;
      }
      const std::uint64_t start = offset.value_or(0);
      const std::uint64_t bufferLength = bufferLengths[*buffer];
      if (!rangeFits(start, *length, bufferLength)) {
        out.error = where + ": range " + std::to_string(start) + ".." +
                    (checkedAdd(start, *length) ? std::to_string(start + *length) : std::string("overflow")) +
                    " is past the end of buffer " + std::to_string(*buffer) + " (" + std::to_string(bufferLength) +
                    " bytes)";
        return false;
      }
      if (stride && (*stride < 4 || *stride > 252 || *stride % 4 != 0)) {
        out.error = where + ": byteStride " + std::to_string(*stride) + " must be a multiple of 4 from 4 to 252";
        return false;
      }
    }
    return true;
  }

  bool images(const json& root, std::size_t bufferViewCount) {
    const json& list = collection(root, "images");
    for (std::size_t i = 0; i < list.size(); ++i) {
      const json& image = list[i];
      const std::string where = at("images", i);
      const auto view = unsignedProperty(image, "bufferView", where, out.error);
      if (!out.error.empty()) {
        return false;
      }
      const auto uriIt = image.find("uri");
      if (view) {
        if (*view >= bufferViewCount) {
          out.error = where + ": bufferView " + std::to_string(*view) + " does not exist (" +
                      std::to_string(bufferViewCount) + " buffer views)";
          return false;
        }
        if (uriIt != image.end()) {
          out.error = where + ": has both uri and bufferView";
          return false;
        }
        continue;
      }
      if (uriIt == image.end()) {
        out.error = where + ": has neither uri nor bufferView";
        return false;
      }
      if (!uriIt->is_string()) {
        out.error = where + ".uri: expected a string";
        return false;
      }
      const std::string uri = uriIt->get<std::string>();
      if (isDataUri(uri)) {
        std::string why;
        const auto data = parseDataUri(uri, &why);
        if (!data) {
          out.error = where + ".uri: " + why;
          return false;
        }
        if (data->mimeType != "image/png" && data->mimeType != "image/jpeg") {
          out.error = where + ".uri: data URI type '" + data->mimeType + "' is not image/png or image/jpeg";
          return false;
        }
      } else {
        const auto size = externalFile(where, uri, in.maxImageFileBytes);
        if (!size) {
          return false;
        }
        if (*size > in.maxImageFileBytes) {
          out.error = where + ": image file '" + uri + "' has " + std::to_string(*size) +
                      " bytes, more than the limit of " + std::to_string(in.maxImageFileBytes);
          return false;
        }
      }
    }
    return true;
  }

  bool assetAndExtensions(const json& root) {
    const auto asset = root.find("asset");
    if (asset == root.end() || !asset->is_object()) {
      out.error = "asset: missing (every glTF file has asset.version)";
      return false;
    }
    const auto version = asset->find("version");
    if (version == asset->end() || !version->is_string()) {
      out.error = "asset.version: missing or not a string";
      return false;
    }
    const std::string v = version->get<std::string>();
    if (v.empty() || v[0] != '2' || (v.size() > 1 && v[1] != '.')) {
      out.error = "asset.version: '" + v + "', only glTF 2.x is supported";
      return false;
    }
    std::vector<std::string> used;
    if (const auto it = root.find("extensionsUsed"); it != root.end()) {
      if (!it->is_array()) {
        out.error = "extensionsUsed: expected an array";
        return false;
      }
      for (const json& e : *it) {
        if (e.is_string()) {
          used.push_back(e.get<std::string>());
        }
      }
    }
    if (const auto it = root.find("extensionsRequired"); it != root.end()) {
      if (!it->is_array()) {
        out.error = "extensionsRequired: expected an array";
        return false;
      }
      for (const json& e : *it) {
        if (!e.is_string()) {
          out.error = "extensionsRequired: expected strings";
          return false;
        }
        const std::string name = e.get<std::string>();
        if (!supportedRequiredExtension(name)) {
          out.error = "extensionsRequired: the model needs " + name + ", which LightLab does not support";
          return false;
        }
        if (std::find(used.begin(), used.end(), name) == used.end()) {
          out.notices.push_back("extensionsRequired: " + name + " is not listed in extensionsUsed");
        }
      }
    }
    return true;
  }
};

}  // namespace

PreflightResult preflightGltfJson(const PreflightInput& input) {
  PreflightResult result;
  json root;
  if (const auto offset = tooDeepAt(input.json, input.maxJsonDepth)) {
    result.error = "JSON: nested deeper than " + std::to_string(input.maxJsonDepth) + " levels (at byte " +
                   std::to_string(*offset) + ")";
    return result;
  }
  try {
    root = json::parse(input.json.begin(), input.json.end());
  } catch (const json::exception& e) {
    // nlohmann's message carries the byte position ("at line 3, column 7").
    std::string what = e.what();
    if (const auto colon = what.find("] "); colon != std::string::npos) {
      what = what.substr(colon + 2);
    }
    result.error = "JSON: " + what;
    return result;
  }
  if (!root.is_object()) {
    result.error = "JSON: the top level must be an object";
    return result;
  }
  Checker check{input, result, {}};
  if (!check.assetAndExtensions(root)) {
    return result;
  }
  for (const char* key : {"accessors", "animations", "buffers", "bufferViews", "cameras", "images", "materials",
                          "meshes", "nodes", "samplers", "scenes", "skins", "textures"}) {
    if (!checkCollection(root, key, result.error)) {
      return result;
    }
  }
  std::vector<std::uint64_t> bufferLengths;
  if (!check.buffers(root, bufferLengths) || !check.bufferViews(root, bufferLengths) ||
      !check.images(root, collection(root, "bufferViews").size())) {
    return result;
  }
  return result;
}

}  // namespace lightlab::assets
