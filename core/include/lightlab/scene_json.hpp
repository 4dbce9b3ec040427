#pragma once

#include "lightlab/scene.hpp"

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace lightlab {

/// One problem in a scene file: where (the key path, e.g.
/// `objects[0].material.shininess`, empty for the whole document or a JSON
/// syntax error) and what was expected.
struct SceneError {
  std::string source;  ///< file name, or a label such as "<png chunk>"
  std::string keyPath;
  std::string message;
  /// "source: keyPath: message", the line the programs print.
  std::string describe() const;
};

struct SceneParseResult {
  std::optional<Scene> scene;      ///< set when there are no errors
  std::vector<SceneError> errors;  ///< every problem found, in file order
  bool ok() const { return scene.has_value(); }
  /// All errors, one per line.
  std::string describe() const;
};

/// `--set key.path=value` overrides, applied to the JSON before validation,
/// so an override is checked by the same rules as the file.
struct SceneOverride {
  std::string keyPath;  ///< e.g. objects[0].material.shininess
  std::string value;    ///< JSON text (128, [1,0,0], "blinn-phong") or a bare word
  friend bool operator==(const SceneOverride&, const SceneOverride&) = default;
};

/// Parses and validates scene JSON as the contract says. `source` names the
/// text in error messages.
SceneParseResult parseScene(std::string_view json, std::string_view source,
                            const std::vector<SceneOverride>& overrides = {});

/// Reads a file and parses it; a missing or unreadable file is an error too.
SceneParseResult loadSceneFile(const std::filesystem::path& path, const std::vector<SceneOverride>& overrides = {});

/// Parses "key.path=value" as given on a command line.
std::optional<SceneOverride> parseOverride(std::string_view text);

/// How sceneToJson lays out its text: indented for files people read and
/// edit, or on one line without spaces where length matters (scene links).
enum class JsonLayout { Indented, Compact };

/// JSON of the contract; parseScene(sceneToJson(s)) == s in either layout.
std::string sceneToJson(const Scene& scene, JsonLayout layout = JsonLayout::Indented);

}  // namespace lightlab
