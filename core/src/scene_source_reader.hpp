#pragma once

// The reader base of the formats whose items name a scene (lesson steps,
// exercise cases): their --set-style overrides, and the scene itself,
// inline, "builtin:ID", or a file relative to the document's folder, with
// the scene's own errors kept under the item's key path.

#include "json_reader.hpp"

#include "lightlab/builtin_scenes.hpp"
#include "lightlab/scene.hpp"
#include "lightlab/scene_json.hpp"

#include <filesystem>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace lightlab::json_reader {

template <typename Json>
class SceneSourceReader : public Reader<Json> {
 public:
  SceneSourceReader(std::string source, std::filesystem::path folder)
      : Reader<Json>(std::move(source)), m_folder(std::move(folder)) {}

 protected:
  static constexpr std::string_view kBuiltinPrefix = "builtin:";

  void readOverrides(const Json& j, const std::string& path, std::vector<SceneOverride>& out) {
    if (!j.is_array()) {
      this->error(path, std::string(R"(expected an array of "key.path=value" strings, got )") + typeName(j));
      return;
    }
    for (std::size_t i = 0; i < j.size(); ++i) {
      const auto o = j[i].is_string() ? parseOverride(j[i].template get<std::string>()) : std::nullopt;
      if (!o) {
        this->error(index(path, i), std::string(R"(expected "key.path=value", as for --set, got )") +
                                        (j[i].is_string() ? "\"" + j[i].template get<std::string>() + "\""
                                                          : std::string(typeName(j[i]))));
        continue;
      }
      out.push_back(*o);
    }
  }

  /// The scene `j` names, with `overrides` applied, into `scene`; `ref`
  /// gets the reference as written ("builtin:ID" or the file's path, empty
  /// for an inline scene). Every problem goes to the error list under `path`.
  void readScene(const Json& j, const std::string& path, const std::vector<SceneOverride>& overrides, std::string& ref,
                 Scene& scene) {
    if (j.is_object()) {
      take(parseScene(j.dump(), this->source(), overrides), path, scene);
      return;
    }
    if (!j.is_string() || j.template get<std::string>().empty()) {
      this->error(path,
                  std::string(R"(expected "builtin:ID", a scene file's path, or a scene object, got )") + typeName(j));
      return;
    }
    ref = j.template get<std::string>();
    if (ref.starts_with(kBuiltinPrefix)) {
      const std::string id = ref.substr(kBuiltinPrefix.size());
      const auto builtin = findBuiltinScene(id);
      if (!builtin) {
        std::string ids;
        for (const BuiltinScene& b : builtinScenes()) {
          ids += (ids.empty() ? "" : ", ") + std::string(b.id);
        }
        this->error(path, "no built-in scene \"" + id + "\" (expected one of: " + ids + ")");
        return;
      }
      take(parseScene(sceneToJson(*builtin), this->source(), overrides), path, scene);
      return;
    }
    const std::filesystem::path file =
        std::filesystem::path(ref).is_absolute() ? std::filesystem::path(ref) : m_folder / ref;
    const SceneParseResult parsed = loadSceneFile(file, overrides);
    for (const SceneError& e : parsed.errors) {
      // The file's own line, naming it: the author fixes it there.
      this->error(path, "the scene file is not valid: " + e.describe());
    }
    if (parsed.scene) {
      scene = *parsed.scene;
    }
  }

  const std::filesystem::path& folder() const { return m_folder; }

 private:
  // The scene's own errors keep their key paths, under the item's:
  // steps[2].scene.lights[0].position.
  void take(const SceneParseResult& parsed, const std::string& path, Scene& scene) {
    for (const SceneError& e : parsed.errors) {
      this->error(e.keyPath.empty() ? path : join(path, e.keyPath), e.message);
    }
    if (parsed.scene) {
      scene = *parsed.scene;
    }
  }

  std::filesystem::path m_folder;
};

}  // namespace lightlab::json_reader
