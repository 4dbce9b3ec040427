// The browser's side of the platform seams. The program sees ordinary files
// in Emscripten's in-memory file system; this file moves them across the
// page's edge: picked files are copied in (/uploads/N/), written files are
// handed out as downloads (/downloads/), the settings folder (/config) is
// mirrored into localStorage, and the clipboard is the browser's.
#include "platform/platform.hpp"
#include "ui/accessible_controls.hpp"
#include "ui/keyboard_focus.hpp"

#include "lightlab/formatted.hpp"
#include "lightlab/translation.hpp"

#include <emscripten.h>

#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

namespace lightlab {

namespace {

// clang-format off
// Opens the page's file picker (web/shell.html's hidden <input>); the files
// chosen are copied into /uploads/N/ and the main one (the model or scene,
// not its buffers) waits in Module.lightlabChosen for lightlab_take_chosen.
EM_JS(void, lightlab_pick_files, (const char* accept), {
  var input = document.getElementById("lightlab-open");
  if (!input) { console.error("LightLab: the page has no #lightlab-open file input"); return; }
  input.accept = UTF8ToString(accept);
  input.value = "";
  input.click();
});
EM_JS(char*, lightlab_take_chosen, (), {
  var chosen = Module.lightlabChosen;
  if (!chosen || chosen.length == 0) return 0;
  var path = chosen.shift();
  var size = lengthBytesUTF8(path) + 1;
  var text = _malloc(size);
  stringToUTF8(path, text, size);
  return text;
});
// Hands a written file to the user as a download named as the file, then
// forgets the page's copy. Each download is also listed in
// window.lightlabDownloads (name and size), which the browser tests read.
EM_JS(void, lightlab_download, (const char* pathText), {
  var path = UTF8ToString(pathText);
  var name = path.substring(path.lastIndexOf("/") + 1);
  var data = FS.readFile(path);
  var type = name.endsWith(".png") ? "image/png" : name.endsWith(".json") ? "application/json" :
             name.endsWith(".glsl") ? "text/plain" : "application/octet-stream";
  var url = URL.createObjectURL(new Blob([data], {type: type}));
  var a = document.createElement("a");
  a.href = url;
  a.download = name;
  document.body.appendChild(a);
  a.click();
  a.remove();
  setTimeout(function() { URL.revokeObjectURL(url); }, 60000);
  (window.lightlabDownloads = window.lightlabDownloads || []).push({name: name, size: data.length});
  FS.unlink(path);
});
EM_JS(void, lightlab_persist_config, (), {
  if (Module.lightlabPersistConfig) Module.lightlabPersistConfig();
});
EM_JS(void, lightlab_copy_text, (const char* text), {
  var s = UTF8ToString(text);
  window.lightlabLastCopied = s;
  if (navigator.clipboard && navigator.clipboard.writeText) {
    navigator.clipboard.writeText(s).catch(function(e) { Module.lightlabCopyFallback(s); });
  } else {
    Module.lightlabCopyFallback(s);
  }
});
// clang-format on

std::string joinedExtensions(const std::vector<std::string>& extensions) {
  std::string accept;
  for (const std::string& e : extensions) {
    accept += (accept.empty() ? "" : ",") + e;
  }
  return accept;
}

class PickerFileChooser final : public FileChooser {
 public:
  void beginOpen(const std::filesystem::path&, const std::vector<std::string>& extensions) override {
    lightlab_pick_files(joinedExtensions(extensions).c_str());
  }
  void beginSave(const std::filesystem::path& suggested, const std::vector<std::string>&, const std::string&) override {
    // A download needs no choice of place: the browser asks, or puts it in
    // its downloads folder. The file is written here, then delivered.
    std::filesystem::path name = suggested.filename();
    if (name.empty()) {
      name = "scene.lightlab.json";
    }
    std::error_code ec;
    std::filesystem::create_directories("/downloads", ec);
    m_pendingSave = std::filesystem::path("/downloads") / name;
  }
  bool choosing() const override { return false; }
  std::optional<Choice> poll() override {
    if (m_pendingSave) {
      Choice c{Purpose::Save, *m_pendingSave};
      m_pendingSave.reset();
      return c;
    }
    if (char* chosen = lightlab_take_chosen()) {
      Choice c{Purpose::Open, std::filesystem::path(chosen)};
      std::free(chosen);
      return c;
    }
    return std::nullopt;
  }

 private:
  std::optional<std::filesystem::path> m_pendingSave;
};

class DownloadExports final : public ExportTarget {
 public:
  std::filesystem::path defaultScreenshotFolder() const override { return "/downloads"; }
  bool folderChoosable() const override { return false; }
  bool backgroundWrites() const override { return false; }
  std::string deliver(const std::filesystem::path& path) override {
    lightlab_download(path.c_str());
    // TRANSLATORS: a file's name; the notice reads "Screenshot saved: lightlab-….png (in the browser's downloads)".
    return formatted(i18n::tr("%s (in the browser's downloads)"), path.filename().c_str());
  }
};

class LocalStorageSettings final : public SettingsStorage {
 public:
  std::filesystem::path folder() const override { return "/config"; }
  void written() override { lightlab_persist_config(); }
};

class BrowserClipboard final : public Clipboard {
 public:
  void copy(const std::string& text) override { lightlab_copy_text(text.c_str()); }
};

// clang-format off
EM_JS(void, lightlab_controls_changed, (const char* json), {
  if (Module.lightlabControls) Module.lightlabControls(UTF8ToString(json));
});
// The page's language, for screen readers: "zh_CN" as "zh-CN", the
// pseudo-locale (accented English) as "en-XA", the tag pseudo-locales take
// (a private-use region: "pseudo" is no language tag); the page's own words
// follow it (web/page.js).
EM_JS(void, lightlab_language_changed, (const char* code), {
  var language = UTF8ToString(code);
  document.documentElement.lang = language === "pseudo" ? "en-XA" : language.replace("_", "-");
  if (Module.lightlabLanguageChanged) Module.lightlabLanguageChanged();
});
EM_JS(void, lightlab_view_described, (const char* text), {
  if (Module.lightlabDescribeView) Module.lightlabDescribeView(UTF8ToString(text));
});
EM_JS(void, lightlab_text_input_changed, (int wanted), {
  Module.lightlabWantsText = wanted != 0;
});
EM_JS(char*, lightlab_page_address, (), {
  var href = String(window.location.href);
  var hash = href.indexOf("#");
  var base = hash < 0 ? href : href.substring(0, hash);
  var size = lengthBytesUTF8(base) + 1;
  var text = _malloc(size);
  stringToUTF8(base, text, size);
  return text;
});
// clang-format on

}  // namespace

// The mirror's elements are page.js's; the controls come as JSON, one
// string a changed frame (a few kB: parsed in well under a millisecond).
class PageMirror final : public AccessibleMirror {
 public:
  PageMirror() { accessible::setRecording(true); }
  void controlsChanged(const std::string& json) override { lightlab_controls_changed(json.c_str()); }
  void textInputChanged(bool wanted) override { lightlab_text_input_changed(wanted ? 1 : 0); }
  void viewDescribed(const std::string& text) override { lightlab_view_described(text.c_str()); }
  void languageChanged(const std::string& code) override { lightlab_language_changed(code.c_str()); }
};

}  // namespace lightlab

extern "C" {
// Called by the page's mirror of the panels (web/page.js) when a student
// operates one of its elements: kind 0 presses control `key` (a button, a
// box, a choice, a section), kind 1 sets its value, kind 2 moves it `value`
// of its own steps (a slider's arrow keys). The control's widget
// applies it on the next frame (the page wakes the viewer for it).
EMSCRIPTEN_KEEPALIVE void lightlab_accessible_input(double key, int kind, double value) {
  lightlab::accessible::post({static_cast<std::uint32_t>(key),
                              kind == 2   ? lightlab::accessible::Input::Kind::Step
                              : kind == 1 ? lightlab::accessible::Input::Kind::SetValue
                                          : lightlab::accessible::Input::Kind::Activate,
                              static_cast<float>(value),
                              {}});
}
// The browser's focus came to the canvas by the keyboard: the view takes the
// keyboard from a panel at once, before the next key arrives (web/page.js).
EMSCRIPTEN_KEEPALIVE void lightlab_keyboard_to_view() {
  lightlab::keyboard_focus::toView();
}
// A text field of the mirror now holds `text` (UTF-8): its widget takes it
// as typed text on the next frame.
EMSCRIPTEN_KEEPALIVE void lightlab_accessible_text(double key, const char* text) {
  lightlab::accessible::Input input;
  input.key = static_cast<std::uint32_t>(key);
  input.kind = lightlab::accessible::Input::Kind::SetText;
  input.text = text ? text : "";
  lightlab::accessible::post(std::move(input));
}
}

namespace lightlab {

namespace {

// clang-format off
// CSS Media Queries 5's prefers-contrast: the system's "increase contrast"
// (macOS, iOS), Windows' contrast themes, or a user's browser setting.
EM_JS(int, lightlab_prefers_more_contrast, (), {
  return window.matchMedia && window.matchMedia("(prefers-contrast: more)").matches ? 1 : 0;
});
// The languages asked for, one a line: the link's ?lang= first, then the
// browser's (navigator.languages, most wanted first). Freed by the caller.
EM_JS(char*, lightlab_preferred_languages, (), {
  var asked = [];
  var lang = new URLSearchParams(window.location.search).get("lang");
  if (lang) asked.push(lang);
  (navigator.languages || [navigator.language || ""]).forEach(function(l) { asked.push(l); });
  var text = asked.join("\n");
  var size = lengthBytesUTF8(text) + 1;
  var out = _malloc(size);
  stringToUTF8(text, out, size);
  return out;
});
// clang-format on

}  // namespace

Platform makePlatform() {
  Platform p;
  p.files = std::make_unique<PickerFileChooser>();
  p.exports = std::make_unique<DownloadExports>();
  p.settings = std::make_unique<LocalStorageSettings>();
  p.clipboard = std::make_unique<BrowserClipboard>();
  p.mirror = std::make_unique<PageMirror>();
  p.inBrowser = true;
  p.prefersMoreContrast = lightlab_prefers_more_contrast() != 0;
  char* languages = lightlab_preferred_languages();
  for (std::string_view rest(languages); !rest.empty();) {
    const std::size_t end = rest.find('\n');
    p.preferredLanguages.emplace_back(rest.substr(0, end));
    rest = end == std::string_view::npos ? std::string_view() : rest.substr(end + 1);
  }
  std::free(languages);
  char* address = lightlab_page_address();
  p.linkBase = address;
  std::free(address);
  return p;
}

}  // namespace lightlab
