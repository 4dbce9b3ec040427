#include "viewer/screenshot_files.hpp"

#include "lightlab/formatted.hpp"
#include "lightlab/translation.hpp"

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
      *error = formatted(i18n::tr("cannot create folder %s: %s"), folder.c_str(), ec.message().c_str());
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
      *error = formatted(i18n::tr("cannot write in %s: %s"), folder.c_str(), std::strerror(errno));
      return std::nullopt;
    }
  }
  *error = formatted(i18n::tr("too many screenshots named lightlab-%s-N.png in %s"), stamp, folder.c_str());
  return std::nullopt;
}

}  // namespace lightlab
