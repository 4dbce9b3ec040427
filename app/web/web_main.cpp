// The web page's entry point: the same ViewerApp as the desktop's, run from
// the browser's animation frames instead of a loop that sleeps. What the
// page's address says (a scene link, ?ui=0) becomes ViewerOptions; the
// settings folder is filled from localStorage before the app reads it.
#include "viewer/exercise_grading.hpp"
#include "viewer/viewer_app.hpp"
#include "window/window.hpp"

#include "lightlab/scene_link.hpp"
#include "lightlab/translation.hpp"

#include <emscripten.h>
#include <sys/stat.h>

#include <atomic>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>

namespace {

// clang-format off
EM_JS(char*, lightlab_location_part, (int which), {
  var text = which == 0 ? String(window.location.hash) : String(window.location.search);
  var size = lengthBytesUTF8(text) + 1;
  var out = _malloc(size);
  stringToUTF8(text, out, size);
  return out;
});
EM_JS(void, lightlab_restore_config, (), {
  if (Module.lightlabRestoreConfig) Module.lightlabRestoreConfig();
});
EM_JS(void, lightlab_frames_drawn, (double count), {
  window.lightlabFrames = count;
});
EM_JS(void, lightlab_started, (), {
  if (Module.lightlabStarted) Module.lightlabStarted();
});
EM_JS(void, lightlab_failed, (), {
  if (Module.lightlabFailed) Module.lightlabFailed();
});
// clang-format on

std::string locationPart(int which) {
  char* text = lightlab_location_part(which);
  std::string s = text;
  std::free(text);
  return s;
}

// ?ui=0 (also among other parameters): the embed mode.
bool embedAsked(const std::string& search) {
  const std::string key = "ui=0";
  for (std::size_t at = search.find(key); at != std::string::npos; at = search.find(key, at + 1)) {
    const bool starts = at > 0 && (search[at - 1] == '?' || search[at - 1] == '&');
    const bool ends = at + key.size() == search.size() || search[at + key.size()] == '&';
    if (starts && ends) {
      return true;
    }
  }
  return false;
}

// #open=builtin:ID (also among other parameters): a built-in scene,
// lesson, challenge or exercise by name, the short link a course page gives
// to builtin:lesson-lighting or builtin:exercise-phong-specular. Only
// built-ins: the page has no other files.
std::string builtinAsked(const std::string& fragment) {
  const std::string key = "open=builtin:";
  for (std::size_t at = fragment.find(key); at != std::string::npos; at = fragment.find(key, at + 1)) {
    if (at == 0 || fragment[at - 1] == '#' || fragment[at - 1] == '&') {
      const std::size_t start = at + std::string("open=").size();
      return fragment.substr(start, fragment.find('&', start) - start);
    }
  }
  return {};
}

std::unique_ptr<lightlab::ViewerApp>& app() {
  static std::unique_ptr<lightlab::ViewerApp> instance;
  return instance;
}

// The app's window, for lightlab_wake (set by the app while it runs).
std::atomic<lightlab::Window*> appWindow{nullptr};
const std::atomic<bool> neverInterrupted{false};

void oneFrame() {
  lightlab::ViewerApp& a = *app();
  const std::uint64_t before = a.framesDrawn();
  a.update();
  if (a.framesDrawn() != before) {
    lightlab_frames_drawn(static_cast<double>(a.framesDrawn()));
  }
}

}  // namespace

extern "C" {
// Called by the page when it is hidden or closed (web/shell.html): a page is
// never shut down, so this is when settings and the scene are kept.
EMSCRIPTEN_KEEPALIVE void lightlab_save_state() {
  if (app()) {
    app()->saveState();
  }
}

// Called by the page when something arrived that no input event announces
// (files picked in the file input, web/page.js): the next animation frame
// draws, and so looks at it, instead of waiting for the mouse to move.
EMSCRIPTEN_KEEPALIVE void lightlab_wake() {
  if (lightlab::Window* w = appWindow.load()) {
    w->wakeUp();
  }
}

// The page's own text (web/page.js's lightlabTr): `english` in the current
// language, from the same catalogs as the canvas's, with their fallback to
// the English. The result is valid until the language changes, or is
// `english` itself: the page reads it at once.
EMSCRIPTEN_KEEPALIVE const char* lightlab_tr(const char* english) {
  return lightlab::i18n::tr(english);
}

// For the browser tests (tests/web/page_language_test.mjs): the characters of
// the current language's catalog that the canvas's font draws as a fallback
// glyph, one after another (UTF-8, freed by the caller): empty when every one
// has its own glyph. The atlas is rebuilt on the frame after a language change.
EMSCRIPTEN_KEEPALIVE char* lightlab_missing_glyphs() {
  const std::string missing = lightlab::languageGlyphsMissing();
  char* out = static_cast<char*>(std::malloc(missing.size() + 1));
  std::memcpy(out, missing.c_str(), missing.size() + 1);
  return out;
}
}

int main() {
  // Emscripten 3.1.6 starts a program with umask 0777 (its syscall stub)
  // where a POSIX process has 022: every file written through io/atomic_file
  // (which applies the umask) would get mode 0, and the page could then
  // neither read its settings back nor keep them in localStorage.
  umask(022);
  lightlab_restore_config();
  lightlab::ViewerOptions options;
  options.embed = embedAsked(locationPart(1));
  std::string problem;
  if (auto json = lightlab::sceneJsonFromLinkFragment(locationPart(0), &problem)) {
    options.sceneText = std::move(*json);
  } else if (!problem.empty()) {
    options.sceneTextProblem = problem;
  } else {
    options.sceneFile = builtinAsked(locationPart(0));
  }
  app() = std::make_unique<lightlab::ViewerApp>(std::move(options));
  app()->setInterruptFlag(&neverInterrupted, &appWindow);
  // Students' code runs in the page's own context, a few cases a frame: the
  // code is accepted only when its work is bounded (checkStudentCode).
  app()->setExerciseGrading(lightlab::makeInPageExerciseGrading());
  if (!app()->init()) {
    lightlab_failed();  // the page says so where "Loading" was; the console has why
    return 1;
  }
  lightlab_started();
  // 0: the browser's frame rate; false: main returns and the page lives on.
  emscripten_set_main_loop(oneFrame, 0, false);
  return 0;
}
