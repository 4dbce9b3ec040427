#include "io/atomic_file.hpp"

#include <cerrno>
#include <cstring>
#include <system_error>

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

std::optional<std::string> writeFileAtomically(const std::filesystem::path& path, const FileContentWriter& write) {
  const std::string name = path.string();
  std::filesystem::path folder = path.parent_path();
  if (folder.empty()) {
    folder = ".";
  }
  std::error_code ec;
  if (!std::filesystem::is_directory(folder, ec)) {
    return name + ": cannot write: folder '" + folder.string() + "' does not exist";
  }
  if (std::filesystem::is_directory(path, ec)) {
    return name + ": cannot write: is a folder";
  }
  // Hidden, beside the file, unique (mkstemp): two writers never share one.
  std::string temp = (folder / ("." + path.filename().string() + ".XXXXXX")).string();
  const int fd = mkstemp(temp.data());
  if (fd < 0) {
    return name + ": cannot write into '" + folder.string() + "': " + std::strerror(errno);
  }
  std::FILE* file = fdopen(fd, "wb");
  if (!file) {
    const int err = errno;
    close(fd);
    std::remove(temp.c_str());
    return name + ": cannot write: " + std::strerror(err);
  }
  std::optional<std::string> problem = write(file);
  // A short write (a full disk) may only show when the buffer is flushed;
  // fsync makes the content durable before the rename makes it visible.
  if (!problem && std::fflush(file) != 0) {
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
  if (!problem && std::rename(temp.c_str(), name.c_str()) != 0) {
    problem = std::strerror(errno);
  }
  if (problem) {
    std::remove(temp.c_str());
    return name + ": cannot write: " + *problem;
  }
  return std::nullopt;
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
