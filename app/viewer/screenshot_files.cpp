#include "viewer/screenshot_files.hpp"

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <ctime>

#include <fcntl.h>
#include <unistd.h>

namespace lightlab {

namespace fs = std::filesystem;

std::optional<fs::path> reserveScreenshotPath(const fs::path& folder, std::chrono::system_clock::time_point when,
                                              std::string* error) {
  std::error_code ec;
  if (!fs::is_directory(folder, ec)) {
    fs::create_directories(folder, ec);
    if (ec) {
      *error = "cannot create folder " + folder.string() + ": " + ec.message();
      return std::nullopt;
    }
  }
  const std::time_t t = std::chrono::system_clock::to_time_t(when);
  std::tm local{};
  localtime_r(&t, &local);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", &local);
  for (int n = 1; n < 10000; ++n) {
    const std::string name =
        std::string("lightlab-") + stamp + (n == 1 ? std::string() : "-" + std::to_string(n)) + ".png";
    const fs::path path = folder / name;
    const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
    if (fd >= 0) {
      ::close(fd);
      return path;
    }
    if (errno != EEXIST) {
      *error = "cannot write in " + folder.string() + ": " + std::strerror(errno);
      return std::nullopt;
    }
  }
  *error = "too many screenshots named lightlab-" + std::string(stamp) + "-N.png in " + folder.string();
  return std::nullopt;
}

}  // namespace lightlab
