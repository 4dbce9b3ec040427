#pragma once

// What the viewer needs from the machine it runs on, besides the window
// (window/window.hpp): where files come from and where they go, where
// settings live, the clipboard. One small interface each. The desktop's
// implementations are in desktop_platform.cpp, the browser's in
// web_platform.cpp; a build compiles exactly one of the two, and the viewer
// (viewer/) talks only to these interfaces.

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace lightlab {

/// Opening and saving files. The desktop draws its own file dialog (Debian
/// has no native one we may rely on); the browser shows its file picker for
/// opening, and saves through a download, so it needs no choice at all.
class FileChooser {
 public:
  enum class Purpose { Open, Save };
  struct Choice {
    Purpose purpose = Purpose::Open;
    /// A path the program can open or write with the standard library: on
    /// the web a file in the page's memory file system, where the picked
    /// files were copied (a .gltf with the buffers chosen beside it).
    std::filesystem::path path;
  };

  virtual ~FileChooser() = default;
  /// Starts asking for a file to open, of one of `extensions` (".json").
  virtual void beginOpen(const std::filesystem::path& start, const std::vector<std::string>& extensions) = 0;
  /// Starts asking where to save; `suggested` is the name to offer,
  /// `heading` says what is saved ("Save the lesson as JSON").
  virtual void beginSave(const std::filesystem::path& suggested, const std::vector<std::string>& extensions,
                         const std::string& heading) = 0;
  /// Whether a choice is being made (the desktop's dialog has the keyboard).
  virtual bool choosing() const = 0;
  /// Called once a frame, inside the ImGui frame: draws the desktop's dialog
  /// and returns the choice once it is made.
  virtual std::optional<Choice> poll() = 0;
};

/// Where written files end up. On the desktop a file LightLab wrote stays
/// where it was written; the browser hands it to the user as a download (the
/// file's name is the download's) and forgets its copy.
class ExportTarget {
 public:
  virtual ~ExportTarget() = default;
  /// Where screenshots go when the user has chosen no folder.
  virtual std::filesystem::path defaultScreenshotFolder() const = 0;
  /// Whether the folder for screenshots can be chosen (the browser's
  /// downloads go where the browser puts them).
  virtual bool folderChoosable() const = 0;
  /// Whether a big PNG may be encoded on a worker thread while the loop goes
  /// on (the browser build has no threads).
  virtual bool backgroundWrites() const = 0;
  /// `path` is written completely. Returns how to tell the user where it is.
  virtual std::string deliver(const std::filesystem::path& path) = 0;
};

/// Where settings, imgui.ini and the last scene live between runs.
class SettingsStorage {
 public:
  virtual ~SettingsStorage() = default;
  /// A folder of files (ConfigStore's); may not exist yet.
  virtual std::filesystem::path folder() const = 0;
  /// Files in folder() changed: the browser copies them into its storage.
  virtual void written() = 0;
};

class Clipboard {
 public:
  virtual ~Clipboard() = default;
  virtual void copy(const std::string& text) = 0;
};

/// What a screen reader is given: the web page's mirror of the panels as
/// HTML elements (web/page.js), and the view described in words. None on
/// the desktop, where GLFW exposes no accessibility tree.
class AccessibleMirror {
 public:
  virtual ~AccessibleMirror() = default;
  /// The panels' controls changed: ui/accessible_controls' controlsJson.
  virtual void controlsChanged(const std::string& json) = 0;
  /// Whether Dear ImGui has the keyboard for text (an editor, a field), so
  /// that Tab and Escape stay the editor's.
  virtual void textInputChanged(bool wanted) = 0;
  /// What the view shows, in words (viewer/view_description), once a change settled.
  virtual void viewDescribed(const std::string& text) = 0;
  /// The language the page now speaks ("es", "zh_CN"): `<html lang>`, so a
  /// screen reader reads the names in it.
  virtual void languageChanged(const std::string& code) = 0;
};

/// The set for this build.
struct Platform {
  std::unique_ptr<FileChooser> files;
  std::unique_ptr<ExportTarget> exports;
  std::unique_ptr<SettingsStorage> settings;
  std::unique_ptr<Clipboard> clipboard;
  std::unique_ptr<AccessibleMirror> mirror;  ///< null on the desktop
  /// In a web page: no Quit, no shader files to reload, browser shortcuts.
  bool inBrowser = false;
  /// The browser asks for more contrast (CSS `prefers-contrast: more`): a
  /// first start, with no theme saved, opens in the high-contrast theme.
  bool prefersMoreContrast = false;
  /// The languages the user asked for, most wanted first, as the system or
  /// the browser says them ("es_ES.UTF-8", "de-AT"): LANGUAGE, LC_ALL,
  /// LC_MESSAGES, LANG on the desktop; `?lang=` then navigator.languages in
  /// a page. View ▸ Language overrides them (i18n::chooseLanguage picks).
  std::vector<std::string> preferredLanguages;
  /// The address a scene link starts with (the web page's, up to its `#`);
  /// empty where scenes are not handed on as links (the desktop).
  std::string linkBase;
};

/// The desktop's Platform, or the browser's in the web build.
Platform makePlatform();

}  // namespace lightlab
