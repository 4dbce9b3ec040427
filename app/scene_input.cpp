#include "scene_input.hpp"

#include "image/png_file.hpp"

#include "lightlab/builtin_lessons.hpp"
#include "lightlab/builtin_scenes.hpp"

#include <fstream>
#include <iterator>

namespace lightlab {

SceneParseResult loadSceneInput(const std::filesystem::path& path, const std::vector<SceneOverride>& overrides) {
  const std::string text = path.string();
  if (text.starts_with(kBuiltinPrefix)) {
    const auto scene = findBuiltinScene(text.substr(kBuiltinPrefix.size()));
    if (!scene) {
      std::string ids;
      for (const BuiltinScene& b : builtinScenes()) {
        ids += (ids.empty() ? "" : ", ") + std::string(b.id);
      }
      return SceneParseResult{std::nullopt,
                              {SceneError{text, "", "no such built-in scene (expected one of: " + ids + ")"}}};
    }
    // Through JSON so that overrides get the same validation as files.
    return parseScene(sceneToJson(*scene), text, overrides);
  }
  if (!looksLikePng(path)) {
    return loadSceneFile(path, overrides);
  }
  const PngReadResult png = readPng(path, false);
  const std::string name = path.string();
  if (!png.error.empty()) {
    return SceneParseResult{std::nullopt, {SceneError{name, "", png.error}}};
  }
  if (!png.sceneJson) {
    return SceneParseResult{
        std::nullopt,
        {SceneError{name, "",
                    std::string("this PNG has no LightLab scene (no iTXt chunk '") + kPngSceneKeyword +
                        "'); only images that LightLab saved can be opened as scenes"}}};
  }
  return parseScene(*png.sceneJson, name + " (" + kPngSceneKeyword + ")", overrides);
}

std::optional<LessonParseResult> loadLessonInput(const std::filesystem::path& path) {
  const std::string text = path.string();
  if (text.starts_with(kBuiltinPrefix)) {
    auto lesson = findBuiltinLesson(std::string_view(text).substr(kBuiltinPrefix.size()));
    if (!lesson) {
      return std::nullopt;  // a built-in scene, or an unknown id loadSceneInput explains
    }
    LessonParseResult r;
    r.lesson = std::move(lesson);
    return r;
  }
  if (path.extension() != ".json") {
    return std::nullopt;
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    return std::nullopt;
  }
  const std::string json((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (!looksLikeLesson(json)) {
    return std::nullopt;
  }
  return parseLesson(json, text, path.parent_path());
}

}  // namespace lightlab
