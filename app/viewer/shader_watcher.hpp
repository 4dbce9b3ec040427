#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <string>

namespace lightlab {

/// Notices edits to the shader files in a folder (.vert, .frag, .glsl) by
/// polling their modification times and sizes: a handful of stat() calls,
/// cheap enough to run once a second from the idle loop (the loop wakes for
/// it, draws nothing, and sleeps again: far under the 2% idle budget).
/// Without a folder (the shaders are embedded) it does nothing.
class ShaderWatcher {
 public:
  static constexpr double kPollSeconds = 1.0;

  ShaderWatcher() = default;
  explicit ShaderWatcher(std::optional<std::filesystem::path> folder);

  bool active() const { return m_folder.has_value(); }
  const std::optional<std::filesystem::path>& folder() const { return m_folder; }

  /// Seconds from `now` to the next poll; negative when inactive.
  double secondsToNextPoll(double now) const;
  /// Polls when due (or `force`). True when a file was added, removed or
  /// changed since the last poll: the caller rebuilds the programs.
  bool poll(double now, bool force = false);

 private:
  struct Stamp {
    std::filesystem::file_time_type time;
    std::uintmax_t size = 0;
    friend bool operator==(const Stamp&, const Stamp&) = default;
  };
  std::map<std::string, Stamp> scan() const;
  std::optional<std::filesystem::path> m_folder;
  std::map<std::string, Stamp> m_stamps;
  double m_nextPoll = 0.0;
};

}  // namespace lightlab
