#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

namespace lightlab {

/// The student's function for one exercise, as typed in the editor panel:
/// it starts as the exercise's stub and is kept in the settings folder
/// (`<folder>/<key>.glsl`, written through io/atomic_file), so a restart,
/// a crash or opening another scene never costs the student their work.
/// Reset to stub keeps the text it replaces beside it
/// (`<key>.before-reset.glsl`), so even that can be undone by hand.
class ExerciseWork {
 public:
  ExerciseWork() = default;

  /// The work kept for `key` in `folder`, or the stub when none is kept
  /// yet. When the kept file exists but cannot be read, the stub is shown,
  /// `*problem` says why (naming the file), and keep() never overwrites
  /// that file: what is in it may be the student's.
  static ExerciseWork open(const std::filesystem::path& folder, const std::string& key, std::string stub,
                           std::string* problem);

  const std::string& text() const { return m_text; }
  const std::string& stub() const { return m_stub; }
  const std::filesystem::path& file() const { return m_file; }
  bool isStub() const { return m_text == m_stub; }
  /// Typed since the last keep().
  bool unkept() const { return m_unkept; }

  /// The editor's text changed.
  void setText(std::string text);
  /// Back to the stub; the text it replaces goes to `<key>.before-reset.glsl`
  /// (nullopt, or why that could not be written: the text is then kept).
  /// An earlier copy there is never overwritten: the next goes to
  /// `<key>.before-reset-2.glsl`, `-3`, ... (keptBeside() names it).
  std::optional<std::string> resetToStub();

  /// A function loaded from a file (a .glsl opened or dropped) replaces the
  /// text; the text it replaces goes to `<key>.before-load.glsl` unless it
  /// is the stub or the same (nullopt, or why that could not be written:
  /// the text is then kept).
  std::optional<std::string> load(std::string text);

  /// Where the last resetToStub() or load() kept the text it replaced
  /// (empty if it kept none).
  const std::filesystem::path& keptBeside() const { return m_keptBeside; }

  /// Writes the text to file() if it changed since the last keep() (the
  /// folder is created). nullopt, or a message naming the file.
  std::optional<std::string> keep();

 private:
  std::filesystem::path m_file;
  std::string m_stub;
  std::string m_text;
  bool m_unkept = false;
  bool m_readOnly = false;  // the kept file exists but could not be read
  std::filesystem::path m_keptBeside;

  // `notKept`: the message when the old text cannot be kept first, a format with one %s (why).
  std::optional<std::string> replaceKeepingBeside(std::string text, const char* suffix, const char* notKept);
};

/// A file name for an exercise's kept work: the exercise's id when it is a
/// plain name (letters, digits, '-', '_', '.'; not starting with '.'), for a
/// built-in; otherwise, and for exercises from files (two files may share an
/// id), the id's safe characters and a hash of `origin` (the file's absolute path).
std::string exerciseWorkKey(std::string_view id, std::string_view origin);

}  // namespace lightlab
