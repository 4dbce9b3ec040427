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

/// writeFileAtomically for text already in memory.
std::optional<std::string> writeTextAtomically(const std::filesystem::path& path, std::string_view text);

}  // namespace lightlab
