#pragma once

#include <chrono>
#include <filesystem>
#include <optional>
#include <string>

namespace lightlab {

/// Claims a new file name in `folder` for a screenshot taken at `when`:
/// lightlab-YYYYMMDD-HHMMSS.png, or with -2, -3, ... when that exists. The
/// file is created empty with O_EXCL, so two screenshots in the same second
/// (or another program) never get the same name; the caller writes over it
/// or removes it. Creates `folder` if needed. nullopt with `error` set when
/// the folder cannot be made or written.
std::optional<std::filesystem::path> reserveScreenshotPath(const std::filesystem::path& folder,
                                                           std::chrono::system_clock::time_point when,
                                                           std::string* error);

}  // namespace lightlab
