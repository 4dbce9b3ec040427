#pragma once

#include "lightlab/lesson.hpp"

#include <filesystem>
#include <string>
#include <string_view>

namespace lightlab {

/// How `lightlab render LESSON.json -o FOLDER/` makes a handout.
struct HandoutRequest {
  Lesson lesson;
  std::string source;                 ///< the lesson's name in messages (its file, or builtin:ID)
  std::filesystem::path sceneFolder;  ///< where the steps' relative glTF paths resolve (the lesson's folder)
  std::filesystem::path output;       ///< the folder; created when missing (its parent must exist)
  int width = 1280;
  int height = 720;
  bool lightMarkers = false;
  bool verbose = false;
};

/// One PNG per step, `01-<title-slug>.png`, … (each as the viewer draws
/// the step: its split or difference view, normal matrix and term
/// isolation, the drawn normals and the probe's arrows, the labels the view
/// shows painted in, the step's scene in its lightlab:scene chunk), and `index.html` beside them: the lesson's title,
/// each step's number, title, image and notes, printable and needing
/// nothing else. The page's words, the steps' titles and notes (their
/// own translations, else the catalogs': lightlab/text_translations.hpp)
/// and the words of the labels in the images are in the current language
/// (i18n::useLanguage: `lightlab render --lang es`), the page's
/// `<html lang>` says which; the files keep their English names, and the
/// formulas (α = 32) stay as they are. Every image is drawn before any file is written, and a
/// failed write removes what this run wrote: a handout is whole or absent.
/// Prints each file written on stdout, each problem on stderr; returns the
/// exit code (0, or 1).
int writeHandout(const HandoutRequest& request);

/// The handout's page (exposed for its test): `images[i]` is step i's file name.
/// In the current language, as writeHandout says.
std::string handoutHtml(const Lesson& lesson, const std::vector<std::string>& images, int width, int height);

/// `<html lang>`'s value for a language code: "es", "zh-CN" for zh_CN,
/// "en-XA" for the pseudo-locale.
std::string handoutLanguageTag(std::string_view code);

}  // namespace lightlab
