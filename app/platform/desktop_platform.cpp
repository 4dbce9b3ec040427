// The desktop's side of the platform seams: the ImGui file dialog, files
// that stay where they were written, settings under $XDG_CONFIG_HOME, and
// the system clipboard through GLFW (which Dear ImGui's backend talks to).
#include "platform/platform.hpp"

#include "ui/file_dialog.hpp"

#include <imgui.h>

#include <cstdlib>
#include <string>
#include <string_view>

namespace lightlab {

namespace {

namespace fs = std::filesystem;

// ~/Pictures/LightLab when it exists or can be created, else the current
// folder.
fs::path picturesFolder() {
  if (const char* home = std::getenv("HOME"); home && *home) {
    fs::path pictures = fs::path(home) / "Pictures" / "LightLab";
    std::error_code ec;
    if (fs::is_directory(pictures, ec) || fs::create_directories(pictures, ec)) {
      return pictures;
    }
  }
  std::error_code ec;
  const fs::path current = fs::current_path(ec);
  return ec ? fs::path(".") : current;
}

// $XDG_CONFIG_HOME/lightlab, or ~/.config/lightlab. Not created here.
fs::path configFolder() {
  if (const char* xdg = std::getenv("XDG_CONFIG_HOME"); xdg && *xdg && fs::path(xdg).is_absolute()) {
    return fs::path(xdg) / "lightlab";
  }
  if (const char* home = std::getenv("HOME"); home && *home) {
    return fs::path(home) / ".config" / "lightlab";
  }
  return fs::path(".lightlab");
}

class DialogFileChooser final : public FileChooser {
 public:
  void beginOpen(const std::filesystem::path& start, const std::vector<std::string>& extensions) override {
    m_purpose = Purpose::Open;
    m_dialog.open(FileDialog::Mode::Open, start, extensions);
  }
  void beginSave(const std::filesystem::path& suggested, const std::vector<std::string>& extensions,
                 const std::string& heading) override {
    m_purpose = Purpose::Save;
    m_dialog.open(FileDialog::Mode::Save, suggested, extensions, heading);
  }
  bool choosing() const override { return m_dialog.isOpen(); }
  std::optional<Choice> poll() override {
    if (auto chosen = m_dialog.draw()) {
      return Choice{m_purpose, *chosen};
    }
    return std::nullopt;
  }

 private:
  FileDialog m_dialog;
  Purpose m_purpose = Purpose::Open;
};

class FolderExports final : public ExportTarget {
 public:
  std::filesystem::path defaultScreenshotFolder() const override { return picturesFolder(); }
  bool folderChoosable() const override { return true; }
  bool backgroundWrites() const override { return true; }
  std::string deliver(const std::filesystem::path& path) override { return path.string(); }
};

class XdgSettings final : public SettingsStorage {
 public:
  std::filesystem::path folder() const override { return configFolder(); }
  void written() override {}  // the files are the storage
};

class SystemClipboard final : public Clipboard {
 public:
  void copy(const std::string& text) override { ImGui::SetClipboardText(text.c_str()); }
};

}  // namespace

Platform makePlatform() {
  Platform p;
  p.files = std::make_unique<DialogFileChooser>();
  p.exports = std::make_unique<FolderExports>();
  p.settings = std::make_unique<XdgSettings>();
  p.clipboard = std::make_unique<SystemClipboard>();
  // As gettext reads them: LANGUAGE (a list, "es:de") first, then the locale's.
  if (const char* list = std::getenv("LANGUAGE"); list && *list) {
    for (std::string_view rest(list); !rest.empty();) {
      const std::size_t colon = rest.find(':');
      p.preferredLanguages.emplace_back(rest.substr(0, colon));
      rest = colon == std::string_view::npos ? std::string_view() : rest.substr(colon + 1);
    }
  }
  for (const char* name : {"LC_ALL", "LC_MESSAGES", "LANG"}) {
    if (const char* value = std::getenv(name); value && *value) {
      p.preferredLanguages.emplace_back(value);
      break;
    }
  }
  return p;
}

}  // namespace lightlab
