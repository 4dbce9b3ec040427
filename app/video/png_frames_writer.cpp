#include "video/png_frames_writer.hpp"

#include <cerrno>
#include <cstdio>
#include <cstdlib>  // mkdtemp (POSIX)
#include <cstring>
#include <vector>

namespace lightlab {

namespace fs = std::filesystem;

namespace {

class PngFramesWriter final : public AnimationWriter {
 public:
  PngFramesWriter(const AnimationSettings& settings, fs::path staging)
      : m_settings(settings), m_staging(std::move(staging)) {}
  ~PngFramesWriter() override { cancel(); }

  std::optional<std::string> addFrame(const RgbaImage& image, std::string_view sceneJson) override {
    if (m_staging.empty()) {
      return m_settings.output.string() + ": cannot add a frame: the export was cancelled or finished";
    }
    if (image.width != m_settings.width || image.height != m_settings.height) {
      const std::string problem = m_settings.output.string() + ": frame " + std::to_string(m_names.size()) + " is " +
                                  std::to_string(image.width) + "x" + std::to_string(image.height) + ", not " +
                                  std::to_string(m_settings.width) + "x" + std::to_string(m_settings.height);
      cancel();
      return problem;
    }
    char number[16];
    std::snprintf(number, sizeof number, "-%04zu.png", m_names.size());
    const std::string name = m_settings.frameStem + number;
    if (auto problem = writePngAtomically(m_staging / name, image, std::string(sceneJson))) {
      cancel();
      // Name the file where the user will look for it, not the hidden folder.
      return (m_settings.output / name).string() + ": " + *problem;
    }
    m_names.push_back(name);
    return std::nullopt;
  }

  std::optional<std::string> finish() override {
    if (m_staging.empty()) {
      return m_settings.output.string() + ": cannot finish: the export was cancelled or finished";
    }
    if (m_names.empty()) {
      cancel();
      return m_settings.output.string() + ": an animation needs at least one frame";
    }
    // A rename within one folder tree: each frame appears whole. Should one
    // fail, the frames moved so far are taken back out.
    std::vector<fs::path> moved;
    for (const std::string& name : m_names) {
      std::error_code ec;
      fs::rename(m_staging / name, m_settings.output / name, ec);
      if (ec) {
        for (const fs::path& p : moved) {
          fs::remove(p, ec);
        }
        cancel();
        return (m_settings.output / name).string() + ": cannot write: " + ec.message();
      }
      moved.push_back(m_settings.output / name);
    }
    std::error_code ec;
    fs::remove_all(m_staging, ec);
    m_staging.clear();
    return std::nullopt;
  }

  void cancel() override {
    if (!m_staging.empty()) {
      std::error_code ec;
      fs::remove_all(m_staging, ec);
      m_staging.clear();
    }
  }

  int frameCount() const override { return static_cast<int>(m_names.size()); }

 private:
  AnimationSettings m_settings;
  fs::path m_staging;
  std::vector<std::string> m_names;
};

}  // namespace

std::unique_ptr<AnimationWriter> openPngFramesWriter(const AnimationSettings& settings, std::string* error) {
  std::error_code ec;
  if (!fs::is_directory(settings.output, ec)) {
    *error = settings.output.string() + ": cannot write: folder does not exist";
    return nullptr;
  }
  std::string staging = (settings.output / ("." + settings.frameStem + "-frames.XXXXXX")).string();
  if (!mkdtemp(staging.data())) {
    *error = settings.output.string() + ": cannot write into it: " + std::strerror(errno);
    return nullptr;
  }
  return std::make_unique<PngFramesWriter>(settings, fs::path(staging));
}

}  // namespace lightlab
