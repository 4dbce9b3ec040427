#include "viewer/shader_watcher.hpp"

namespace lightlab {

namespace fs = std::filesystem;

ShaderWatcher::ShaderWatcher(std::optional<fs::path> folder) : m_folder(std::move(folder)) {
  if (m_folder) {
    m_stamps = scan();
  }
}

std::map<std::string, ShaderWatcher::Stamp> ShaderWatcher::scan() const {
  std::map<std::string, Stamp> stamps;
  std::error_code ec;
  for (fs::directory_iterator it(*m_folder, ec), end; !ec && it != end; it.increment(ec)) {
    const fs::path& p = it->path();
    const std::string ext = p.extension().string();
    if (ext != ".vert" && ext != ".frag" && ext != ".glsl") {
      continue;
    }
    std::error_code statError;
    Stamp s;
    s.time = fs::last_write_time(p, statError);
    s.size = fs::file_size(p, statError);
    if (!statError) {
      stamps.emplace(p.filename().string(), s);
    }
  }
  return stamps;
}

double ShaderWatcher::secondsToNextPoll(double now) const {
  if (!m_folder) {
    return -1.0;
  }
  return m_nextPoll > now ? m_nextPoll - now : 0.0;
}

bool ShaderWatcher::poll(double now, bool force) {
  if (!m_folder || (!force && now < m_nextPoll)) {
    return false;
  }
  m_nextPoll = now + kPollSeconds;
  std::map<std::string, Stamp> stamps = scan();
  if (stamps == m_stamps) {
    return false;
  }
  m_stamps = std::move(stamps);
  return true;
}

}  // namespace lightlab
