#include "viewer/screenshot_capture.hpp"

#include "platform/platform.hpp"
#include "ui/notices.hpp"
#include "ui/ui_ranges.hpp"
#include "viewer/screenshot_files.hpp"

#include "lightlab/formatted.hpp"
#include "lightlab/translation.hpp"

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <iostream>

namespace lightlab {

namespace {

std::filesystem::path expandHome(const std::string& text) {
  if (text == "~" || text.starts_with("~/")) {
    if (const char* home = std::getenv("HOME")) {
      return std::filesystem::path(home) / text.substr(text.size() > 1 ? 2 : 1);
    }
  }
  return std::filesystem::path(text);
}

}  // namespace

ScreenshotCapture::Settings screenshotSettingsFor(const ScreenshotSettings& panel, const ExportTarget& exports) {
  const std::filesystem::path folder =
      panel.folder.empty() || !exports.folderChoosable() ? exports.defaultScreenshotFolder() : expandHome(panel.folder);
  return ScreenshotCapture::Settings{panel.withPanels, panel.customSize,
                                     std::clamp(panel.width, 1, ui_ranges::kMaxScreenshotWidth),
                                     std::clamp(panel.height, 1, ui_ranges::kMaxScreenshotHeight), folder};
}

void ScreenshotCapture::capture(bool afterPanels, const Settings& settings, const Sources& sources,
                                const std::string& sceneJson, Notices& notices, double now) {
  const bool wantPanels = settings.withPanels && !settings.customSize;
  if (!m_requested || wantPanels != afterPanels) {
    return;
  }
  m_requested = false;
  std::string error;
  std::optional<RgbaImage> image;
  if (settings.customSize) {
    image = sources.viewAt(settings.width, settings.height, &error);
  } else if (afterPanels) {
    image = sources.window();
  } else {
    image = sources.viewAsDrawn();
    if (!image) {
      error = i18n::tr("nothing is drawn yet");
    }
  }
  if (!image) {
    notices.error(formatted(i18n::tr("Screenshot not taken: %s"), error.c_str()), now);
    return;
  }
  if (!afterPanels) {
    sources.paintLabels(*image);
  }
  const auto path = reserveScreenshotPath(settings.folder, std::chrono::system_clock::now(), &error);
  if (!path) {
    notices.error(formatted(i18n::tr("Screenshot not saved: %s"), error.c_str()), now);
    return;
  }
  PendingWrite pending;
  pending.path = *path;
  if (m_exports->backgroundWrites()) {
    pending.result =
        std::async(std::launch::async, [target = *path, img = std::move(*image), sceneJson, wake = m_wake]() {
          auto problem = writePngAtomically(target, img, sceneJson);
          if (wake) {
            wake();
          }
          return problem;
        });
  } else {
    std::promise<std::optional<std::string>> done;
    done.set_value(writePngAtomically(*path, *image, sceneJson));
    pending.result = done.get_future();
  }
  m_writes.push_back(std::move(pending));
}

std::optional<std::filesystem::path> ScreenshotCapture::collect(Notices& notices, double now) {
  std::optional<std::filesystem::path> saved;
  for (auto it = m_writes.begin(); it != m_writes.end();) {
    if (it->result.wait_for(std::chrono::seconds(0)) != std::future_status::ready) {
      ++it;
      continue;
    }
    if (const auto problem = it->result.get()) {
      std::error_code ec;
      std::filesystem::remove(it->path, ec);  // the empty placeholder
      notices.error(formatted(i18n::tr("Screenshot not saved: %s"), problem->c_str()), now);
    } else {
      saved = it->path;
      std::cout << "screenshot: " << it->path.string() << std::endl;
      notices.info(formatted(i18n::tr("Screenshot saved: %s"), m_exports->deliver(it->path).c_str()), now);
    }
    it = m_writes.erase(it);
  }
  return saved;
}

void ScreenshotCapture::finishAll() {
  for (PendingWrite& w : m_writes) {
    w.result.wait();
  }
}

}  // namespace lightlab
