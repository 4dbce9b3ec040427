#pragma once

#include <cstdio>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <string_view>

namespace lightlab {

/// Writes a file's bytes into `out`. Returns nullopt, or why it could not
/// (the reason only: the caller adds the file name).
using FileContentWriter = std::function<std::optional<std::string>(std::FILE* out)>;

/// The one way LightLab writes a file (PNGs, scene files, settings): `path`
/// ends up holding either what it held before or all of the new content,
/// never part of it, even after a crash or a full disk. The content goes to
/// a temporary file in the same folder (so the rename cannot cross file
/// systems), which is flushed, fsynced and renamed over `path`; on any
/// failure the temporary is removed and `path` is left untouched. The folder
/// must exist: it is not created. The new file gets the permissions of any
/// new file (0666 less the umask).
///
/// Returns nullopt, or a message that names the file and the reason:
///   "out/shot.png: cannot write: folder 'out' does not exist"
///   "/proc/self/x.png: cannot write into '/proc/self': No such file or directory"
std::optional<std::string> writeFileAtomically(const std::filesystem::path& path, const FileContentWriter& write);

/// The same writer for content that arrives over time (an animation's
/// frames): create() makes the temporary beside `path`; the caller writes
/// through stream() (or its file descriptor, or temporaryPath() for a
/// library that reopens the file by name); commit() flushes, fsyncs and
/// renames it over `path`; abandon() (or destruction without commit())
/// removes it, leaving `path` as it was. writeFileAtomically is this class
/// with the content written in one call. Not thread-safe; movable.
class AtomicFile {
 public:
  /// The temporary file, open for writing, or nullopt with `*error` naming
  /// the file and the reason (the same messages as writeFileAtomically).
  static std::optional<AtomicFile> create(const std::filesystem::path& path, std::string* error);

  AtomicFile(AtomicFile&& other) noexcept;
  AtomicFile& operator=(AtomicFile&& other) noexcept;
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;
  ~AtomicFile();

  std::FILE* stream() const { return m_file; }
  const std::filesystem::path& path() const { return m_path; }
  const std::filesystem::path& temporaryPath() const { return m_temp; }

  /// Makes the content `path`'s. Returns nullopt, or a message naming the
  /// file and the reason, in which case the temporary has been removed.
  /// After commit() the object is spent (abandon() does nothing).
  std::optional<std::string> commit();
  /// Removes the temporary; `path` is untouched. Safe to call twice.
  void abandon();

 private:
  AtomicFile(std::filesystem::path path, std::filesystem::path temp, std::FILE* file);
  std::filesystem::path m_path;
  std::filesystem::path m_temp;
  std::FILE* m_file = nullptr;
};

/// writeFileAtomically for text already in memory.
std::optional<std::string> writeTextAtomically(const std::filesystem::path& path, std::string_view text);

}  // namespace lightlab
