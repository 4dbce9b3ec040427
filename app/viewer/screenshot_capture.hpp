#pragma once

#include "image/png_file.hpp"
#include "ui/ui_state.hpp"

#include <filesystem>
#include <functional>
#include <future>
#include <optional>
#include <string>
#include <vector>

namespace lightlab {

class ExportTarget;
class Notices;

/// Screenshots from asking to a file: the request (F12, Ctrl+S, the menu),
/// taking the image at the right point of the frame, a file name that never
/// overwrites one, the PNG written (on a worker where the platform allows,
/// since an 8K PNG takes seconds) and the user told where it went.
class ScreenshotCapture {
 public:
  /// Where the image comes from; the viewer fills these in, since only it
  /// knows what the view shows.
  struct Sources {
    /// The view at a chosen size, drawn offscreen (labels not painted yet).
    std::function<std::optional<RgbaImage>(int width, int height, std::string* error)> viewAt;
    /// The view as drawn this frame, at its size on screen; nullopt before the first frame.
    std::function<std::optional<RgbaImage>()> viewAsDrawn;
    /// The whole window with its panels, as drawn this frame.
    std::function<RgbaImage()> window;
    /// Paints what the view shows over the 3D image (labels, the split's divider).
    std::function<void(RgbaImage&)> paintLabels;
  };
  /// What the Screenshot panel chose.
  struct Settings {
    bool withPanels = false;
    bool customSize = false;
    int width = 0;
    int height = 0;
    std::filesystem::path folder;
  };

  explicit ScreenshotCapture(ExportTarget& exports) : m_exports(&exports) {}
  /// Called from the worker when a background write finishes, so a loop
  /// that sleeps wakes to report it (thread-safe).
  void setWake(std::function<void()> wake) { m_wake = std::move(wake); }

  void request() { m_requested = true; }
  bool requested() const { return m_requested; }
  /// A screenshot is asked for or still being written.
  bool busy() const { return m_requested || !m_writes.empty(); }

  /// Called twice a frame: with `afterPanels` false just after the 3D view
  /// was drawn, true after the panels were drawn on top. Takes the image at
  /// the point the settings ask for and starts writing it.
  void capture(bool afterPanels, const Settings& settings, const Sources& sources, const std::string& sceneJson,
               Notices& notices, double now);

  /// Reports the writes that finished. Returns the path of the last one
  /// saved, if any finished this turn (failures are reported as notices).
  std::optional<std::filesystem::path> collect(Notices& notices, double now);
  /// Waits for every write in progress (on exit).
  void finishAll();

 private:
  struct PendingWrite {
    std::filesystem::path path;
    std::future<std::optional<std::string>> result;
  };
  ExportTarget* m_exports;
  std::function<void()> m_wake;
  bool m_requested = false;
  std::vector<PendingWrite> m_writes;
};

/// The capture settings the Screenshot panel's choices mean: sizes within
/// the panel's limits, the folder with ~ expanded, or the platform's own
/// folder where the panel's is empty or the platform chooses it.
ScreenshotCapture::Settings screenshotSettingsFor(const ScreenshotSettings& panel, const ExportTarget& exports);

}  // namespace lightlab
