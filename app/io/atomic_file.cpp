#include "io/atomic_file.hpp"

#include <cerrno>
#include <cstring>
#include <system_error>
#include <utility>

#include <sys/stat.h>
#include <unistd.h>

namespace lightlab {

namespace {

// The process's umask, read once: reading it means setting it, and setting
// it on every write would race with files other threads create meanwhile.
mode_t processUmask() {
  static const mode_t mask = [] {
    const mode_t m = umask(0);
    umask(m);
    return m;
  }();
  return mask;
}

}  // namespace

std::optional<AtomicFile> AtomicFile::create(const std::filesystem::path& path, std::string* error) {
  const std::string name = path.string();
  std::filesystem::path folder = path.parent_path();
  if (folder.empty()) {
    folder = ".";
  }
  std::error_code ec;
  if (!std::filesystem::is_directory(folder, ec)) {
    *error = name + ": cannot write: folder '" + folder.string() + "' does not exist";
    return std::nullopt;
  }
  if (std::filesystem::is_directory(path, ec)) {
    *error = name + ": cannot write: is a folder";
    return std::nullopt;
  }
  // Hidden, beside the file, unique (mkstemp): two writers never share one.
  std::string temp = (folder / ("." + path.filename().string() + ".XXXXXX")).string();
  const int fd = mkstemp(temp.data());
  if (fd < 0) {
    *error = name + ": cannot write into '" + folder.string() + "': " + std::strerror(errno);
    return std::nullopt;
  }
  std::FILE* file = fdopen(fd, "wb");
  if (!file) {
    const int err = errno;
    close(fd);
    std::remove(temp.c_str());
    *error = name + ": cannot write: " + std::strerror(err);
    return std::nullopt;
  }
  return AtomicFile(path, temp, file);
}

AtomicFile::AtomicFile(std::filesystem::path path, std::filesystem::path temp, std::FILE* file)
    : m_path(std::move(path)), m_temp(std::move(temp)), m_file(file) {}

AtomicFile::AtomicFile(AtomicFile&& other) noexcept
    : m_path(std::move(other.m_path)), m_temp(std::move(other.m_temp)), m_file(std::exchange(other.m_file, nullptr)) {}

AtomicFile& AtomicFile::operator=(AtomicFile&& other) noexcept {
  if (this != &other) {
    abandon();
    m_path = std::move(other.m_path);
    m_temp = std::move(other.m_temp);
    m_file = std::exchange(other.m_file, nullptr);
  }
  return *this;
}

AtomicFile::~AtomicFile() {
  abandon();
}

void AtomicFile::abandon() {
  if (!m_file) {
    return;
  }
  std::fclose(m_file);
  m_file = nullptr;
  std::remove(m_temp.c_str());
}

std::optional<std::string> AtomicFile::commit() {
  if (!m_file) {
    return m_path.string() + ": cannot write: already finished";
  }
  std::FILE* file = std::exchange(m_file, nullptr);
  std::optional<std::string> problem;
  // A short write (a full disk) may only show when the buffer is flushed;
  // fsync makes the content durable before the rename makes it visible.
  if (std::fflush(file) != 0) {
    problem = std::strerror(errno);
  }
  if (!problem && std::ferror(file)) {
    problem = "write error";
  }
  if (!problem && fsync(fileno(file)) != 0) {
    problem = std::strerror(errno);
  }
  // mkstemp makes the file 0600; what LightLab writes should be as readable as any new file.
  if (!problem && fchmod(fileno(file), 0666 & ~processUmask()) != 0) {
    problem = std::strerror(errno);
  }
  if (std::fclose(file) != 0 && !problem) {
    problem = std::strerror(errno);
  }
  if (!problem && std::rename(m_temp.c_str(), m_path.c_str()) != 0) {
    problem = std::strerror(errno);
  }
  if (problem) {
    std::remove(m_temp.c_str());
    return m_path.string() + ": cannot write: " + *problem;
  }
  return std::nullopt;
}

std::optional<std::string> writeFileAtomically(const std::filesystem::path& path, const FileContentWriter& write) {
  std::string error;
  std::optional<AtomicFile> file = AtomicFile::create(path, &error);
  if (!file) {
    return error;
  }
  if (std::optional<std::string> problem = write(file->stream())) {
    file->abandon();
    return path.string() + ": cannot write: " + *problem;
  }
  return file->commit();
}

std::optional<std::string> writeTextAtomically(const std::filesystem::path& path, std::string_view text) {
  return writeFileAtomically(path, [text](std::FILE* out) -> std::optional<std::string> {
    if (std::fwrite(text.data(), 1, text.size(), out) != text.size()) {
      return std::string(std::strerror(errno));
    }
    return std::nullopt;
  });
}

}  // namespace lightlab
