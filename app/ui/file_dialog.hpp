#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace lightlab {

/// A small file chooser drawn with Dear ImGui (Debian has no native dialog
/// package we may rely on): a path field, the folder's entries filtered by
/// extension, and for saving a confirmation before replacing a file.
class FileDialog {
 public:
  enum class Mode { Open, Save };

  /// Opens the dialog on `start` (a file or a folder).
  /// `heading`: the line over the list (empty: what Open or Save of a scene says).
  void open(Mode mode, const std::filesystem::path& start, std::vector<std::string> extensions,
            std::string heading = {});
  bool isOpen() const { return m_open; }

  /// Draws it when open; returns the chosen path once, when confirmed.
  std::optional<std::filesystem::path> draw();

 private:
  void enter(const std::filesystem::path& folder);
  bool accepts(const std::filesystem::path& p) const;

  Mode m_mode = Mode::Open;
  std::string m_heading;
  bool m_open = false;
  bool m_justOpened = false;
  bool m_confirmReplace = false;
  bool m_refocus = false;  // the path field takes the keyboard again (after Enter asked to replace)
  std::filesystem::path m_folder;
  std::string m_pathText;
  std::string m_error;
  std::vector<std::string> m_extensions;
  struct Entry {
    std::string name;
    bool folder = false;
  };
  std::vector<Entry> m_entries;
};

}  // namespace lightlab
