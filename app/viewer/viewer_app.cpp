// The viewer's frame loop and the wiring between its parts: the scene
// document, the start scene, view navigation, the 3D view's drawing,
// screenshot capture, the lesson session, the animation export, the script
// runner, the command table, the panels and the platform seams each live in
// their own files; what is left here is the order of a frame and who hands
// what to whom. About 850 lines: init() wires some twenty parts together,
// run() carries out every command and frame() orders them; split further,
// the order of one frame would be spread over several files.
#include "viewer/viewer_app.hpp"

#include "gl/debug_output.hpp"
#include "gl/driver_heap.hpp"
#include "gl/window_framebuffer.hpp"
#include "io/atomic_file.hpp"
#include "platform/platform.hpp"
#include "render/mesh_library.hpp"
#include "render/scene_renderer.hpp"
#include "scene_input.hpp"
#include "ui/accessible_controls.hpp"
#include "ui/challenge_panel.hpp"
#include "ui/detail_note.hpp"
#include "ui/imgui_layer.hpp"
#include "ui/keyboard_focus.hpp"
#include "ui/layout_check.hpp"
#include "ui/lesson_panel.hpp"
#include "ui/notices.hpp"
#include "ui/panels.hpp"
#include "ui/show_code_window.hpp"
#include "ui/ui_state.hpp"
#include "viewer/animation_export.hpp"
#include "viewer/camera_control.hpp"
#include "viewer/challenge_view.hpp"
#include "viewer/detail_choice.hpp"
#include "viewer/exercise_session.hpp"
#include "viewer/frame_log.hpp"
#include "viewer/lesson_session.hpp"
#include "viewer/light_nudge.hpp"
#include "viewer/model_open.hpp"
#include "viewer/scene_document.hpp"
#include "viewer/scene_view.hpp"
#include "viewer/screenshot_capture.hpp"
#include "viewer/script.hpp"
#include "viewer/shader_watcher.hpp"
#include "viewer/start_scene.hpp"
#include "viewer/teach_tools.hpp"
#include "viewer/undo_history.hpp"
#include "viewer/view_description.hpp"
#include "viewer/view_navigation.hpp"
#include "viewer/viewer_settings.hpp"
#include "viewer/webgl_export.hpp"
#include "window/window.hpp"

#include "lightlab/builtin_exercises.hpp"
#include "lightlab/builtin_lessons.hpp"
#include "lightlab/formatted.hpp"
#include "lightlab/scene_json.hpp"
#include "lightlab/scene_link.hpp"
#include "lightlab/text_translations.hpp"
#include "lightlab/translation.hpp"

#include <imgui.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <iostream>
#include <optional>

namespace lightlab {

namespace fs = std::filesystem;

namespace {

// After any input, draw a few frames: ImGui settles hover and layout
// changes over a frame or two, then the loop sleeps.
constexpr int kFramesAfterInput = 3;

}  // namespace

struct ViewerApp::State {
  ViewerOptions options;
  Platform platform = makePlatform();
  ConfigStore config{platform.settings->folder()};
  ViewerSettings settings;
  std::unique_ptr<Window> window;
  ImGuiLayer imgui;
  std::unique_ptr<SceneRenderer> renderer;
  MeshLibrary meshes;
  SceneView sceneView;
  ChallengeView challengeView;  // the view and score of a challenge step
  DetailChoice detail;          // large meshes simplified while something is dragged

  SceneDocument doc;
  UiState ui;
  Notices notices;
  bool showLightMarkers = true;
  TeachTools teach;  // the Teach menu's tools (probe, comparisons, lessons)
  LessonSession lesson;
  ExerciseSession exercise;  // the open shader exercise (viewer/exercise_session.hpp)
  // The lesson step whose exercise is open (or was closed by the student):
  // a step of kind "exercise" opens its exercise once, as it is shown.
  std::optional<std::size_t> lessonExerciseStep;
  ViewDescription description;        // the view in words, for the page's screen reader
  bool mirroredTextInput = false;     // what the page's mirror was last told (platform.mirror)
  bool exerciseSavePending = false;   // the file chooser's next save is the student's function
  bool webglPageSavePending = false;  // ... or File ▸ Export as WebGL page…'s

  std::vector<KeyEvent> keys;
  std::vector<Command> sceneKeys;  // key presses that edit the scene, for the next frame
  std::vector<std::string> drops;
  // The window's drop callback; `drop FILE` in a script calls it too.
  std::function<void(const std::vector<std::string>&)> onDrop;
  ShaderWatcher shaderWatcher;
  std::uint64_t seenEvents = 0;
  int framesToDraw = kFramesAfterInput;

  ViewNavigation navigation;
  ScreenshotCapture screenshots{*platform.exports};
  FrameLog frameLog = FrameLog::fromEnvironment();
  std::optional<fs::path> layoutCheckFile;  // the script's check-layout, until written
  int layoutCheckFrames = 0;
  std::uint64_t framesDrawn = 0;

  ScriptRunner script;
  std::unique_ptr<AnimationExport> animationExport;  // the desktop's (run_viewer.cpp)

  const std::atomic<bool>* interrupted = nullptr;
  std::atomic<Window*>* windowToWake = nullptr;

  ViewRect view;  // the 3D view in window coordinates, from the last frame

  double now() const { return window->timeSeconds(); }

  // --- scenes -----------------------------------------------------------

  // A scene opened (not a lesson's step) ends the lesson, unless it is a
  // model put into the step's scene.
  void setScene(const Scene& s, const fs::path& base, std::string name, bool keepLesson = false) {
    if (!keepLesson) {
      lesson.close();
      exercise.close(exerciseHands());
    }
    doc.replace(s, base, now());
    resetSceneUiState(ui);
    ui.sceneName = std::move(name);
    window->setTitle("LightLab - " + ui.sceneName);
  }

  // A .gltf / .glb: the object's mesh becomes the model (its material, the
  // camera framed on it); anything else opens as a scene. File ▸ Open,
  // Ctrl+O, a drop, the command line and `open` in a script all come here.
  bool openScene(const std::string& input) {
    if (isModelFile(input)) {
      return openModel(input);
    }
    if (fs::path(input).extension() == ".glsl") {
      return exercise.loadFunction(exerciseHands(), input);  // a student's function, into the open exercise
    }
    if (auto read = readExerciseInput(input)) {
      return openExercise(input, std::move(*read));
    }
    if (auto read = LessonPlayer::read(input)) {
      return openLesson(input, std::move(*read), !input.starts_with("builtin:"));
    }
    std::string error;
    const auto opened = SceneDocument::read(input, &error);
    if (!opened) {
      notices.error(formatted(i18n::tr("Could not open %s:\n%s"), input.c_str(), error.c_str()), now());
      return false;
    }
    setScene(opened->scene, opened->base, opened->name);
    if (!opened->builtin) {
      std::error_code ec;
      settings.lastFile = fs::absolute(fs::path(input), ec).string();
    }
    notices.info(formatted(i18n::tr("Opened %s"), input.c_str()), now());
    return true;
  }

  bool openModel(const std::string& input) {
    const ModelOpenResult r =
        sceneWithModel(doc.scene, doc.base(), fs::path(input), static_cast<std::size_t>(ui.selectedObject), meshes,
                       viewViewport().aspect());
    std::string said;
    for (const std::string& n : r.notices) {
      said += "\n" + n;
    }
    if (!r.scene) {
      // TRANSLATORS: the file, then the loader's error and its notices (each on a line of its own).
      notices.error(formatted(i18n::tr("Could not open %s; the scene stays as it was:\n%s%s"), input.c_str(),
                              r.error.c_str(), said.c_str()),
                    now());
      return false;
    }
    setScene(*r.scene, doc.base(), fs::path(input).filename().string(), true);
    std::error_code ec;
    settings.lastFile = fs::absolute(fs::path(input), ec).string();
    // TRANSLATORS: the file, then the loader's notices (each on a line of its own).
    notices.info(formatted(i18n::tr("Opened the model %s%s"), input.c_str(), said.c_str()), now());
    return true;
  }

  void openBuiltin(const std::string& id) {
    if (findBuiltinExercise(id)) {
      openScene("builtin:" + id);
      return;
    }
    if (findBuiltinLesson(id)) {
      openScene("builtin:" + id);
      return;
    }
    if (auto b = SceneDocument::builtin(id)) {
      setScene(b->scene, b->base, b->name);
    }
  }

  void saveScene(const fs::path& path) {
    if (auto problem = doc.saveAs(path)) {
      notices.error(formatted(i18n::tr("Scene not saved: %s"), problem->c_str()), now());
      return;
    }
    std::error_code ec;
    settings.lastFile = fs::absolute(path, ec).string();
    ui.sceneName = path.filename().string();
    window->setTitle("LightLab - " + ui.sceneName);
    notices.info(formatted(i18n::tr("Scene saved: %s"), platform.exports->deliver(path).c_str()), now());
  }

  // --- lessons (viewer/lesson_session.hpp) -------------------------------

  LessonSession::Viewer lessonHands() { return {doc, ui, notices, *window, platform, settings, now()}; }

  bool openLesson(const std::string& input, LessonParseResult read, bool fromFile) {
    const bool opened = lesson.open(lessonHands(), input, std::move(read), fromFile);
    if (opened && exercise.active() && !lessonExerciseStep) {
      // An exercise opened on its own ends with the lesson that replaces it
      // (a step of the lesson that is an exercise opens its own next frame).
      exercise.close(exerciseHands());
    }
    framesToDraw = std::max(framesToDraw, kFramesAfterInput);
    return opened;
  }

  void showStep(std::size_t index) {
    lesson.show(lessonHands(), index);
    framesToDraw = std::max(framesToDraw, kFramesAfterInput);
  }

  // --- shader exercises (viewer/exercise_session.hpp) --------------------

  ExerciseSession::Viewer exerciseHands() { return {notices, now()}; }

  // An exercise from a file, builtin:exercise-ID or a lesson's step (which
  // keeps the lesson, its bar and its name in the title).
  bool openExercise(const std::string& input, ExerciseParseResult read, bool inLesson = false) {
    if (!read.ok()) {
      notices.error(formatted(i18n::tr("Could not open the exercise %s:\n%s"), input.c_str(), read.describe().c_str()),
                    now());
      return false;
    }
    if (!inLesson) {
      lesson.close();
    }
    exercise.open(exerciseHands(), input, std::move(*read.exercise));
    showExerciseCase(0, !inLesson);
    if (!inLesson && !input.starts_with(kBuiltinPrefix)) {
      std::error_code ec;
      settings.lastFile = fs::absolute(fs::path(input), ec).string();
    }
    // TRANSLATORS: "Grade" is the exercise panel's button.
    notices.info(formatted(i18n::tr("Opened the exercise %s: write the function in the editor; Grade compares it "
                                    "with the reference on every test case"),
                           input.c_str()),
                 now());
    return true;
  }

  void showExerciseCase(std::size_t index, bool rename) {
    doc.replace(exercise.scene(index), exercise.folder(), now());
    resetSceneUiState(ui);
    if (rename) {
      ui.sceneName = shownText(exercise.exercise()->title);  // as its panel names it
      window->setTitle("LightLab - " + ui.sceneName);
    }
    framesToDraw = std::max(framesToDraw, kFramesAfterInput);
  }

  // A lesson step of kind "exercise" opens its exercise; leaving it closes it.
  void syncLessonExercise() {
    std::optional<std::size_t> step;
    if (lesson.active() && lesson.player().step().kind == "exercise") {
      step = lesson.player().current();
    }
    if (step == lessonExerciseStep) {
      return;
    }
    if (lessonExerciseStep) {
      exercise.close(exerciseHands());
    }
    lessonExerciseStep = step;
    if (!step) {
      return;
    }
    const std::string& ref = lesson.player().step().exerciseRef;
    std::string input = ref;
    if (!ref.starts_with(kBuiltinPrefix) && fs::path(ref).is_relative()) {
      input = (lesson.player().folder() / ref).string();
    }
    if (auto read = readExerciseInput(input)) {
      openExercise(input, std::move(*read), true);
    } else {
      notices.error(
          formatted(i18n::tr("This step's exercise %s is not there, or is not an exercise file"), ref.c_str()), now());
    }
  }

  float drawExercisePanel(float top) {
    std::optional<std::size_t> showCase;
    bool close = false;
    const float width = exercise.panel(exerciseHands(), top, ui.presentation.on, &showCase, &close);
    if (showCase) {
      showExerciseCase(*showCase, false);
    }
    if (close) {
      exercise.close(exerciseHands());
      notices.info(i18n::tr("Exercise closed; your function is kept for the next time you open it"), now());
    }
    if (exercise.takeDownloadAsked()) {
      // The desktop's dialog asks where; the browser's "choice" is a download of this name.
      exerciseSavePending = true;
      webglPageSavePending = false;
      platform.files->beginSave(exercise.functionFileName(), {".glsl"},
                                i18n::tr("Save your function (the file you hand in)"));
    }
    return width;
  }

  // --- File ▸ Export as WebGL page… (viewer/webgl_export.hpp) -------------

  void beginWebglPageExport() {
    lesson.forgetSave();
    exerciseSavePending = false;
    webglPageSavePending = true;  // the desktop's dialog asks where; the browser's "choice" is a download
    const bool starter = ui.webglExport.chosenStarter() != nullptr;
    const std::string title = webglPageTitle(ui.sceneName) + (starter ? "-starter" : "");
    platform.files->beginSave(suggestedWebglPagePath(title, settings.lastFile), {".html"},
                              starter ? i18n::tr("Export the scene as an assignment starter (one .html file)")
                                      : i18n::tr("Export the scene as a WebGL page (one .html file)"));
  }

  // The whole page or nothing: a refused mesh or a failed write leaves
  // what was at `path` as it was, and the viewer goes on.
  void exportWebglPage(const fs::path& path) {
    std::optional<ViewerStarter> starter;
    if (const std::string* choice = ui.webglExport.chosenStarter()) {
      starter = starterFor(*choice, exercise.exercise(), exercise.input());
      if (!starter) {
        notices.error(formatted(i18n::tr("Not exported (nothing was written): the exercise %s is no longer open"),
                                choice->c_str()),
                      now());
        return;
      }
    }
    const WebglPage page = viewerWebglPage(doc.scene, doc.base(), webglPageTitle(ui.sceneName), meshes,
                                           ShaderFileSource::fromEnvironment(), starter ? &*starter : nullptr);
    if (starter) {
      // Its cases were drawn offscreen: the window's framebuffer again for the rest of the frame.
      const WindowSize fb = window->framebufferSize();
      gl::bindWindow(fb.width, fb.height);
    }
    if (!page.ok()) {
      std::string why;
      for (const std::string& e : page.errors) {
        why += "\n" + e;
      }
      // TRANSLATORS: %s is a file; the reasons follow, one a line, each in English (they name the scene's key paths).
      notices.error(formatted(i18n::tr("Not exported to %s (nothing was written):"), path.string().c_str()) + why,
                    now());
      return;
    }
    if (const auto problem = writeWebglPage(path, page)) {
      notices.error(formatted(i18n::tr("Not exported (nothing was written): %s"), problem->c_str()), now());
      return;
    }
    notices.info(formatted(i18n::tr("WebGL page exported: %s"), platform.exports->deliver(path).c_str()), now());
  }

  void saveExerciseFunction(const fs::path& path) {
    if (auto problem = exercise.saveFunction(path)) {
      notices.error(formatted(i18n::tr("Your function is not saved: %s"), problem->c_str()), now());
      return;
    }
    notices.info(formatted(i18n::tr("Your function is saved: %s"), platform.exports->deliver(path).c_str()), now());
  }

  // --- input ------------------------------------------------------------

  void onKey(const KeyEvent& e) {
    if (platform.files->choosing()) {
      return;  // the dialog has the keyboard
    }
    const KeyboardFocus focus{imgui.wantsTextInput(), lesson.active(), keyboard_focus::inPanels()};
    if (auto c = commandForKey(e, focus)) {
      if (editsScene(*c)) {
        sceneKeys.push_back(*c);  // with the frame's panel edits: one undo step each
      } else {
        run(*c);
      }
    }
  }

  // The arrow keys on the selected light (not in a challenge: its lights
  // are part of what is to be found).
  void moveSelectedLight(Command c, bool inChallenge) {
    if (doc.scene.lights.empty() || inChallenge) {
      return;
    }
    ui.selectedLight = std::clamp(ui.selectedLight, 0, static_cast<int>(doc.scene.lights.size()) - 1);
    const LightNudge nudge = c == Command::LightLeft     ? LightNudge::Left
                             : c == Command::LightRight  ? LightNudge::Right
                             : c == Command::LightUp     ? LightNudge::Up
                             : c == Command::LightDown   ? LightNudge::Down
                             : c == Command::LightNearer ? LightNudge::Nearer
                                                         : LightNudge::Farther;
    Light& light = doc.scene.lights[static_cast<std::size_t>(ui.selectedLight)];
    light = nudgeLight(light, drawnCamera(), nudge);
  }

  void selectNextLight() {
    if (doc.scene.lights.empty()) {
      return;
    }
    const int count = static_cast<int>(doc.scene.lights.size());
    ui.selectedLight = (std::clamp(ui.selectedLight, 0, count - 1) + 1) % count;
    notices.info(formatted(i18n::tr("Light %d of %d selected: the arrow keys move it"), ui.selectedLight + 1, count),
                 now());
  }

  // The keyboard's camera moves start from the camera as drawn, as the mouse's do.
  void moveCameraByKey(Command c) {
    if (doc.scene.camera.frame) {
      doc.scene.camera = drawnCamera();
      doc.scene.camera.frame = false;
    }
    Camera& camera = doc.scene.camera;
    constexpr float kStepDeg = 5.0f;
    switch (c) {
      case Command::OrbitLeft: camera = camera_control::orbitByDegrees(camera, -kStepDeg, 0.0f); break;
      case Command::OrbitRight: camera = camera_control::orbitByDegrees(camera, kStepDeg, 0.0f); break;
      case Command::OrbitUp: camera = camera_control::orbitByDegrees(camera, 0.0f, -kStepDeg); break;
      case Command::OrbitDown: camera = camera_control::orbitByDegrees(camera, 0.0f, kStepDeg); break;
      case Command::ZoomIn: camera = camera_control::zoom(camera, 1.0f); break;
      case Command::ZoomOut: camera = camera_control::zoom(camera, -1.0f); break;
      default: break;
    }
    sceneChanged();
  }

  void keyboardToPanels() {
    static constexpr const char* kColumns[] = {"Controls", "Challenge", "Exercise"};
    keyboard_focus::toggle(kColumns, 3);
    framesToDraw = std::max(framesToDraw, kFramesAfterInput);
  }

  // Every command, from a key, a menu, a button or a script, is carried
  // out here.
  void run(Command c) {
    switch (c) {
      case Command::OpenScene: openDialog(FileChooser::Purpose::Open); break;
      case Command::SaveScene: openDialog(FileChooser::Purpose::Save); break;
      case Command::CopyLink: copySceneLink(); break;
      case Command::Screenshot: screenshots.request(); break;
      case Command::ExportAnimation:
        if (animationExport && !animationExport->running()) {
          ui.animationExport.open = true;
          framesToDraw = std::max(framesToDraw, kFramesAfterInput);  // a new window appears a frame late
          setAnimationDefaults(ui.animationExport, doc.scene, ui.selectedObject);
        }
        break;
      case Command::ExportWebglPage:
        ui.webglExport.open = true;
        fillStarterChoices(ui.webglExport, exercise.exercise(), exercise.input());
        framesToDraw = std::max(framesToDraw, kFramesAfterInput);  // a new window appears a frame late
        break;
      case Command::ReloadShaders: reloadShaders(); break;
      case Command::Quit:
        if (!platform.inBrowser) {
          window->requestClose();
        }
        break;
      case Command::Undo: undoEdit(); break;
      case Command::Redo: redoEdit(); break;
      case Command::TogglePanels:
        if (!options.embed) {
          ui.panelsVisible = !ui.panelsVisible;
        }
        break;
      case Command::FullScreen: window->setFullScreen(!window->fullScreen()); break;
      case Command::Escape:
        if (ui.helpOpen) {
          ui.helpOpen = false;
        } else if (window->fullScreen()) {
          window->setFullScreen(false);
        }
        break;
      case Command::Presentation:
        ui.presentation.on = !ui.presentation.on;
        ui.lesson.showNotes = !ui.presentation.on;  // the room shows the view; N shows the notes again
        applyPresentation();
        break;
      case Command::FrameCamera: frameCamera(); break;
      case Command::ResetCamera: resetCamera(); break;
      case Command::Help: ui.helpOpen = !ui.helpOpen; break;
      case Command::OrbitLeft:
      case Command::OrbitRight:
      case Command::OrbitUp:
      case Command::OrbitDown:
      case Command::ZoomIn:
      case Command::ZoomOut: moveCameraByKey(c); break;
      case Command::SelectNextLight: selectNextLight(); break;
      case Command::KeyboardToPanels: keyboardToPanels(); break;
      default:
        if (lesson.run(lessonHands(), c)) {
          framesToDraw = std::max(framesToDraw, kFramesAfterInput);
        }
        break;
    }
  }

  void openDialog(FileChooser::Purpose purpose) {
    lesson.forgetSave();
    webglPageSavePending = false;
    fs::path start = settings.lastFile.empty() ? fs::path() : fs::path(settings.lastFile);
    if (purpose == FileChooser::Purpose::Open) {
      // .bin and images: a .gltf's buffers, chosen together with it in a browser.
      platform.files->beginOpen(start, {".json", ".png", ".gltf", ".glb", ".bin", ".jpg", ".jpeg", ".glsl"});
    } else {
      // *.lightlab.json: the name the desktop's MIME type knows as a LightLab scene.
      if (!start.empty() && start.extension() != ".json") {
        start.replace_extension(".lightlab.json");
      }
      platform.files->beginSave(start.empty() ? fs::path("scene.lightlab.json") : start, {".json"},
                                i18n::tr("Save the scene as JSON"));
    }
  }

  // File ▸ Copy link: the page's address with the scene, or the lesson, in
  // its fragment. A lesson's steps that name scene files carry them inline:
  // the page that opens the link has no files.
  void copySceneLink() {
    if (platform.linkBase.empty()) {
      return;
    }
    std::string json = sceneToJson(doc.scene, JsonLayout::Compact);
    if (lesson.active()) {
      json = lesson.linkJson();
    }
    const std::string link = platform.linkBase + "#" + sceneLinkFragment(json);
    platform.clipboard->copy(link);
    const long characters = static_cast<long>(link.size());
    notices.info(formatted(lesson.active() ? i18n::trn("Link to this lesson copied (%zu character)",
                                                       "Link to this lesson copied (%zu characters)", characters)
                                           : i18n::trn("Link to this scene copied (%zu character)",
                                                       "Link to this scene copied (%zu characters)", characters),
                           link.size()),
                 now());
  }

  Viewport viewViewport() const {
    return Viewport{std::max(1, static_cast<int>(std::lround(view.width))),
                    std::max(1, static_cast<int>(std::lround(view.height)))};
  }

  Camera drawnCamera() { return effectiveCamera(doc.scene, meshes, doc.base(), viewViewport().aspect()); }

  void frameCamera() {
    Camera c = drawnCamera();
    doc.scene.camera = framedOn(c, meshes.sceneBounds(doc.scene, doc.base()), viewViewport().aspect());
    doc.scene.camera.frame = false;
    sceneChanged();
  }

  void resetCamera() {
    doc.scene.camera = doc.asOpened().camera;
    sceneChanged();
  }

  void sceneChanged() { doc.changed(now()); }

  // --- undo, presentation, models -----------------------------------------

  // Into a kept snapshot: assignment reuses its vectors' and strings'
  // storage, so the frame's before/after pair allocates nothing once it has
  // seen the scene's size.
  void takeSnapshot(EditSnapshot& into) const {
    into.scene = doc.scene;
    into.matchHighlight = ui.matchHighlight;
    into.phongShininess = ui.phongShininess;
  }
  EditSnapshot snapshot() const {
    EditSnapshot s;
    takeSnapshot(s);
    return s;
  }
  EditSnapshot editBefore, editAfter;  // frame()'s, kept between frames for their storage

  void applySnapshot(const EditSnapshot& s) {
    doc.scene = s.scene;
    ui.matchHighlight = s.matchHighlight;
    ui.phongShininess = s.phongShininess;
    sceneChanged();
    framesToDraw = std::max(framesToDraw, 2);
  }

  void undoEdit() {
    if (auto s = doc.history().undo(snapshot())) {
      applySnapshot(*s);
    }
  }

  void redoEdit() {
    if (auto s = doc.history().redo(snapshot())) {
      applySnapshot(*s);
    }
  }

  void applyPresentation() {
    imgui.setAppearance(presentation::uiScale(ui.presentation), ui.theme);
    framesToDraw = std::max(framesToDraw, kFramesAfterInput);
  }

  void applyModelNormals() { applyNormalChoice(ui.model, meshes); }

  // The language of everything drawn from the next frame on: View ▸
  // Language's, or the system's (the browser's) best shipped match.
  void applyLanguage() {
    if (ui.language.empty() || !i18n::useLanguage(ui.language)) {
      ui.language.clear();  // an unknown saved code: follow the system
      i18n::useLanguage(i18n::chooseLanguage(platform.preferredLanguages));
    }
    if (platform.mirror) {
      platform.mirror->languageChanged(i18n::currentLanguage());
    }
    imgui.languageChanged();
    framesToDraw = std::max(framesToDraw, kFramesAfterInput);
  }

  // --- rendering --------------------------------------------------------

  // `changedIn`: the folder whose file changed, when that is why.
  void reloadShaders(const std::string& changedIn = {}) {
    teach.reloadShaders();  // Show code's templates too
    std::string error;
    if (!renderer) {
      renderer = SceneRenderer::create(ShaderFileSource::fromEnvironment(), &error);
      if (!renderer) {
        notices.error(formatted(i18n::tr("Shaders failed to build:\n%s"), error.c_str()), now());
        return;
      }
    } else if (!renderer->reloadShaders(&error)) {
      notices.error(formatted(i18n::tr("Shader reload failed; the last good shaders stay:\n%s"), error.c_str()), now());
      return;
    }
    notices.info(changedIn.empty() ? std::string(i18n::tr("Shaders reloaded"))
                                   : formatted(i18n::tr("Shaders reloaded (a file in %s changed)"), changedIn.c_str()),
                 now());
  }

  RenderOptions renderOptions() const {
    RenderOptions o;
    o.drawLightMarkers = showLightMarkers;
    o.drawDirectionalMarkers = showLightMarkers;
    teach.adjust(o, ui);
    return o;
  }

  // What the 3D view shows this frame (SceneView draws it).
  SceneView::Shown shown() {
    return SceneView::Shown{doc.scene, doc.base(), ui, meshes, teach, renderer.get(), renderOptions(), &exercise};
  }

  // The 3D view, with large meshes at the detail viewer/detail_choice.hpp
  // chooses: simplified while the camera, a light or a slider is dragged
  // (or the wheel turns), full otherwise and in any frame a screenshot reads.
  void drawView(WindowSize framebuffer, WindowSize windowSize) {
    const bool wheel = ImGui::GetIO().MouseWheel != 0.0f && !imgui.wantsMouse();
    const bool slider = ImGui::IsAnyItemActive() && ImGui::IsMouseDown(ImGuiMouseButton_Left);
    detail.observe(navigation.dragging() || slider || wheel, now());
    const auto purpose = screenshots.requested() ? DetailChoice::Purpose::Screenshot : DetailChoice::Purpose::View;
    meshes.setDetail(detail.detailFor(purpose, now()));
    // Counted before the view is drawn: counting resolves the scene's meshes
    // at this detail, which takes a copy that has just become ready into use,
    // so the note and the picture (drawn again for it) agree.
    const std::optional<TriangleCounts> counts = meshes.detail() == MeshDetail::Simplified
                                                     ? std::optional(meshes.triangleCounts(doc.scene, doc.base()))
                                                     : std::nullopt;
    if (const Challenge* shownChallenge = lesson.challenge()) {
      challengeView.draw(renderer.get(), doc.scene, *shownChallenge, meshes, doc.base(), view, framebuffer, windowSize,
                         notices, now());
      challengeCaptions(view, challengeView.panel());
    } else {
      sceneView.draw(shown(), view, framebuffer, windowSize, notices, now());
    }
    const bool simplified = counts && counts->simplified();
    if (simplified) {
      detailNote(view, simplifiedNoteText(*counts));
    }
    meshes.setDetail(MeshDetail::Full);  // picking, the probe, exports and screenshots use the full meshes
    detail.viewDrawn(simplified);
  }

  // --- screenshots ------------------------------------------------------

  void captureScreenshot(bool afterPanels, WindowSize framebuffer) {
    if (screenshots.requested()) {
      const SceneView::Shown drawn = shown();
      screenshots.capture(afterPanels, screenshotSettingsFor(ui.screenshot, *platform.exports),
                          sceneView.screenshotSources(drawn, view, framebuffer, notices, now()), sceneToJson(doc.scene),
                          notices, now());
    }
  }

  void collectWrites() {
    if (auto saved = screenshots.collect(notices, now())) {
      ui.lastScreenshot = saved->string();
      framesToDraw = std::max(framesToDraw, 1);
    }
  }

  // --- animation export (viewer/animation_export.hpp) ---------------------

  bool exporting() const { return animationExport && animationExport->running(); }

  AnimationExport::Context exportContext() {
    const Viewport v = viewViewport();
    return {doc.scene,
            doc.base(),
            ui.selectedObject,
            meshes,
            screenshotSettingsFor(ui.screenshot, *platform.exports).folder,
            v.width,
            v.height};
  }

  void exportStarted(const std::optional<std::string>& problem) {
    ui.animationExport.error = problem.value_or("");
    ui.animationExport.running = exporting();
    if (problem) {
      notices.error(formatted(i18n::tr("Animation not exported: %s"), problem->c_str()), now());
    }
  }

  // A few frames per UI frame (30 ms), so the window stays responsive.
  void exportFrames(WindowSize framebuffer) {
    if (!exporting() || !renderer) {
      return;
    }
    const auto outcome = animationExport->step(*renderer, meshes, std::chrono::milliseconds(30));
    gl::bindWindow(framebuffer.width, framebuffer.height);
    AnimationExportUi& e = ui.animationExport;
    e.running = exporting();
    e.progress = animationExport->progress();
    e.status = animationExport->status();
    if (outcome && outcome->path) {
      notices.info(formatted(i18n::tr("Animation exported: %s"), platform.exports->deliver(*outcome->path).c_str()),
                   now());
    } else if (outcome) {
      e.error = outcome->message;
      notices.error(outcome->message, now());
    }
  }

  // --- script -----------------------------------------------------------

  ScriptRunner::Hands scriptHands() {
    ScriptRunner::Hands h;
    h.key = [this](const KeyEvent& e) { onKey(e); };
    h.set = [this](const std::string& assignment) -> std::optional<std::string> {
      const auto o = parseOverride(assignment);
      if (!o) {
        return "expected key.path=value";
      }
      SceneParseResult parsed = parseScene(sceneToJson(doc.scene), options.scriptFile, {*o});
      if (!parsed.ok()) {
        return parsed.describe();
      }
      const EditSnapshot before = snapshot();
      doc.scene = *parsed.scene;
      doc.history().push(before, snapshot());
      sceneChanged();
      return std::nullopt;
    };
    h.open = [this](const std::string& file) { openScene(file); };
    h.drop = [this](const std::string& file) { onDrop({file}); };
    h.teach = [this](const std::string& what) { return teach.command(what, ui); };
    h.quit = [this]() { window->requestClose(); };
    h.exportAnimation = [this](const std::string& argument) -> std::optional<std::string> {
      if (!animationExport) {
        return "this build has no animation export";
      }
      exportStarted(animationExport->startFromScript(argument, ui.animationExport, exportContext()));
      return std::nullopt;  // reported by exportStarted
    };
    h.cancelExport = [this]() {
      if (animationExport) {
        animationExport->cancel();
      }
    };
    h.checkLayout = [this](const std::string& file) {
      accessible::setRecording(true);  // on the desktop only while a check needs it
      layoutCheckFile = file;
      layoutCheckFrames = 2;  // the frame now under way started before recording did
    };
    return h;
  }

  // check-layout FILE: what ui/layout_check finds in the controls of one
  // whole frame, "controls N" then a problem a line, written whole.
  void checkLayoutAtFrameEnd() {
    if (!platform.mirror) {
      accessible::endFrame();  // the page's mirror ends the list's frames; here no one else does
    }
    if (--layoutCheckFrames > 0) {
      framesToDraw = std::max(framesToDraw, 1);
      return;
    }
    std::string text = "controls " + std::to_string(accessible::controls().size()) + "\n";
    for (const std::string& problem : layoutProblems(accessible::controls())) {
      text += problem + "\n";
    }
    if (const auto failed = writeTextAtomically(*layoutCheckFile, text)) {
      notices.error(*failed, now());
    }
    layoutCheckFile.reset();
    if (!platform.mirror) {
      accessible::setRecording(false);
    }
  }

  void runScript() {
    const bool ready =
        !screenshots.busy() && !layoutCheckFile && (!exporting() || script.nextIs(ScriptCommand::Kind::CancelExport));
    if (script.step(ready, now(), scriptHands(), notices)) {
      framesToDraw = std::max(framesToDraw, 2);
    }
  }

  // --- the loop ---------------------------------------------------------

  double timeout() const {
    if (framesToDraw > 0 || navigation.dragging() || script.running() || screenshots.requested() || exporting() ||
        (renderer && renderer->hasProgramsToPrepare())) {
      return 0.0;
    }
    double t = notices.secondsToNextChange(window->timeSeconds());
    auto earliest = [&t](double s) { t = t < 0.0 ? s : std::min(t, s); };
    if (const double autosave = doc.secondsToAutosave(now()); autosave >= 0.0) {
      earliest(autosave);
    }
    if (screenshots.busy()) {
      earliest(0.25);  // the worker wakes us; this is only a safety net
    }
    if (const double full = detail.secondsToFullDetail(now()); full >= 0.0) {
      earliest(full);  // the full meshes again once a drag has ended
    }
    if (const double poll = shaderWatcher.secondsToNextPoll(window->timeSeconds()); poll >= 0.0) {
      earliest(poll);  // a wake-up that draws nothing unless a shader file changed
    }
    if (const double check = exercise.secondsToNextUpdate(now()); check >= 0.0) {
      earliest(check);  // a pause in typing ends, or a check's result is to be collected
    }
    if (const double describe = description.secondsToDue(now()); describe >= 0.0) {
      earliest(describe);  // the view's words, once a change has settled
    }
    return t;
  }

  void autosave(bool force) {
    if (options.embed) {
      return;  // an embedded view must not change what the full page opens with
    }
    std::string error;
    if (doc.autosave(config, now(), force, &error)) {
      if (!error.empty()) {
        notices.error(formatted(i18n::tr("Could not keep the scene for next time: %s"), error.c_str()), now());
      }
      platform.settings->written();
    }
  }

  // The panels' places and sizes (imgui.ini), a few seconds after they moved.
  void keepPanelLayout() {
    if (options.embed) {
      return;
    }
    std::string error;
    if (imgui.saveLayout(false, &error)) {
      if (!error.empty()) {
        notices.error(formatted(i18n::tr("Could not keep the panel layout for next time: %s"), error.c_str()), now());
      }
      platform.settings->written();
    }
  }

  // The scene as this frame drew it, for its words (the page's screen
  // reader): only a drawn frame can have changed it.
  void observeDrawnView() {
    if (platform.mirror) {
      Scene drawn = doc.scene;
      drawn.camera = drawnCamera();
      drawn.camera.frame = false;
      description.observe(drawn, viewViewport().aspect(), now(), viewNote());
    }
  }

  // What the Teach tools make of the view, in words: a split, a difference.
  std::string viewNote() const {
    const TeachState& t = ui.teach;
    using i18n::tr;
    if (t.difference) {
      std::string note = t.splitMatched
                             ? tr("Difference view: |Phong − Blinn-Phong| with the matched exponent e', black "
                                  "where equal")
                             : tr("Difference view: |Phong − Blinn-Phong|, black where equal");
      if (t.differenceMax >= 0) {
        // TRANSLATORS: the view's note above, then the largest difference of any pixel (0 to 255).
        return formatted(tr("%s; the largest difference is %d/255"), note.c_str(), t.differenceMax);
      }
      return note;
    }
    switch (t.split) {
      case SplitMode::Models:
        return t.splitMatched
                   ? tr("Split view: Phong on the left, Blinn-Phong with the matched exponent e' on the right")
                   : tr("Split view: Phong on the left, Blinn-Phong on the right");
      case SplitMode::Shading: return tr("Split view: per vertex on the left, per fragment on the right");
      case SplitMode::Off: break;
    }
    return {};
  }

  // The view in words to the page, once the scene as drawn has settled.
  void describeView() {
    if (!platform.mirror) {
      return;
    }
    if (auto text = description.take(now())) {
      platform.mirror->viewDescribed(*text);
    }
  }

  // The panels' controls to the page's mirror, when they changed this frame.
  void publishControls() {
    if (layoutCheckFile) {
      checkLayoutAtFrameEnd();
    }
    if (!platform.mirror) {
      return;
    }
    if (accessible::endFrame()) {
      platform.mirror->controlsChanged(accessible::controlsJson(accessible::controls()));
    }
    const bool text = imgui.wantsTextInput();
    if (text != mirroredTextInput) {
      mirroredTextInput = text;
      platform.mirror->textInputChanged(text);
    }
  }

  void frame() {
    const WindowSize framebuffer = window->framebufferSize();
    const WindowSize windowSize = window->windowSize();
    imgui.beginFrame();
    syncLessonExercise();
    takeSnapshot(editBefore);
    const Scene& before = editBefore.scene;
    const int generation = doc.generation();
    showSelectedModel(doc.scene, doc.base(), ui.selectedObject, meshes, ui.model);
    lesson.fillUi(lessonHands());
    ui.canUndo = doc.history().canUndo();
    ui.canRedo = doc.history().canRedo();
    UiActions actions;
    bool changed = false;
    float top = 0.0f, left = 0.0f;
    const Viewport lastView = viewViewport();
    const Challenge* challenge = lesson.challenge();
    if (ui.panelsVisible) {
      top = mainMenuBar(ui, actions, window->fullScreen());
      // A challenge's own column replaces the sidebar: only its parameters move.
      left = exercise.active() ? drawExercisePanel(top)
             : challenge
                 ? challengePanel(doc.scene, *challenge, challengeView.panel(), ui.presentation.on, top, &changed)
                 : sidebar(doc.scene, ui, actions, top, lastView.width, lastView.height, &changed);
    }
    helpWindow(ui);
    aboutWindow(ui);
    animationExportWindow(doc.scene, ui.selectedObject, ui.animationExport, actions);
    if (ui.webglExport.open && ui.webglExport.titlesLanguage != i18n::languageGeneration()) {
      fillStarterChoices(ui.webglExport, exercise.exercise(), exercise.input());  // the language changed
    }
    webglExportWindow(ui.webglExport, actions);
    if (auto chosen = platform.files->poll()) {
      if (chosen->purpose == FileChooser::Purpose::Open) {
        openScene(chosen->path.string());
      } else if (std::exchange(webglPageSavePending, false)) {
        exportWebglPage(chosen->path);
      } else if (std::exchange(exerciseSavePending, false)) {
        saveExerciseFunction(chosen->path);
      } else if (lesson.savePending()) {
        lesson.save(lessonHands(), chosen->path);
      } else {
        saveScene(chosen->path);
      }
    }
    const float width = std::max(1.0f, static_cast<float>(windowSize.width) - left);
    float bottom = 0.0f;
    if (ui.lesson.open && !options.embed) {
      // The lesson's bar and notes take their room from the view.
      top += lessonBar(ui, actions, ViewRect{left, top, width, static_cast<float>(windowSize.height) - top});
      bottom = lessonNotes(ui, actions, ViewRect{left, top, width, static_cast<float>(windowSize.height) - top});
    }
    view = ViewRect{left, top, width, std::max(1.0f, static_cast<float>(windowSize.height) - top - bottom)};
    const Camera cameraAfterPanels = doc.scene.camera;
    // A challenge draws no light markers (the target's would give its light away): none to drag.
    changed |= navigation.handleMouse(doc.scene, ui, view, showLightMarkers && !challenge, imgui.wantsMouse(),
                                      [this] { return drawnCamera(); });
    changed |= teach.frame(doc.scene, ui, meshes, doc.base(), view, navigation.orbitStartedThisFrame());
    if (const auto copy = teach.takeCopy()) {
      platform.clipboard->copy(copy->text);
      notices.info(copy->notice, now());
    }
    notices.draw(view, now());
    exercise.viewCaptions(view);
    publishControls();  // every window of the frame is drawn: the lesson's strips, the Teach windows

    if (actions.builtinScene) {
      openBuiltin(*actions.builtinScene);
    }
    if (actions.lessonTextEdited) {
      lesson.textEdited(ui);
    }
    if (actions.goToStep && lesson.active()) {
      showStep(*actions.goToStep);
    }
    // Undo and redo come after this frame's edits are recorded.
    const auto isUndo = [](Command c) { return c == Command::Undo || c == Command::Redo; };
    for (Command c : actions.commands) {
      if (!isUndo(c)) {
        run(c);
      }
    }
    for (Command c : std::exchange(sceneKeys, {})) {
      moveSelectedLight(c, challenge != nullptr);
    }
    if (changed || doc.scene != before) {
      sceneChanged();
    }
    if (generation == doc.generation()) {
      // Camera moves with the mouse or F / R are not undo steps.
      takeSnapshot(editAfter);
      editAfter.scene.camera = cameraAfterPanels;
      doc.history().observe(editBefore, editAfter, ImGui::IsAnyItemActive() || navigation.draggingLight());
    }
    for (Command c : actions.commands) {
      if (isUndo(c)) {
        run(c);
      }
    }
    if (actions.presentationChanged || actions.themeChanged) {
      applyPresentation();
    }
    if (actions.modelNormalsChanged) {
      applyModelNormals();
    }
    if (actions.languageChanged) {
      applyLanguage();
    }
    if (actions.startAnimationExport && animationExport) {
      exportStarted(renderer ? animationExport->start(ui.animationExport, exportContext())
                             : std::optional<std::string>(i18n::tr("the shaders did not build")));
    }
    if (actions.cancelAnimationExport && animationExport) {
      animationExport->cancel();
    }
    if (actions.exportWebglPage) {
      beginWebglPageExport();
    }
    exportFrames(framebuffer);

    drawView(framebuffer, windowSize);
    captureScreenshot(false, framebuffer);
    imgui.endFrame();
    captureScreenshot(true, framebuffer);
    observeDrawnView();
    keepPanelLayout();
    window->swapBuffers();
  }
};

ViewerApp::ViewerApp(ViewerOptions options) : m_state(std::make_unique<State>()) {
  m_state->options = std::move(options);
}

ViewerApp::~ViewerApp() {
  shutdown();
}

bool ViewerApp::init() {
  State& s = *m_state;
  gl::keepHeapForDrawing();
  // What reading the settings says is in the system's language (the saved choice is applied below).
  const std::vector<std::string> catalogProblems = i18n::useShippedLanguages();
  i18n::useLanguage(i18n::chooseLanguage(s.platform.preferredLanguages));
  std::vector<std::string> startNotices;
  s.settings = s.config.loadSettings(&startNotices);
  s.ui.platform.browser = s.platform.inBrowser;
  s.ui.platform.quit = !s.platform.inBrowser;
  s.ui.platform.sceneLinks = !s.platform.linkBase.empty();
  s.ui.platform.screenshotFolder = s.platform.exports->folderChoosable();
  s.exercise.setWorkFolder(s.config.folder() / "exercises");
  s.exercise.setFilesKeptByName(s.platform.inBrowser);
  s.exercise.setHooks({[&s] {
                         const WindowSize fb = s.window->framebufferSize();
                         gl::bindWindow(fb.width, fb.height);
                       },
                       [&s] { s.platform.settings->written(); }});
  settingsToUi(s.settings, s.ui);
  s.ui.panelsVisible = s.ui.panelsVisible && !s.options.embed;
  s.applyModelNormals();
  s.applyLanguage();
  for (const std::string& problem : catalogProblems) {
    startNotices.push_back(formatted(i18n::tr("A translation is left out: %s"), problem.c_str()));
  }
  s.meshes.enableSimplifiedCopies();
  if (!s.settings.theme && s.platform.prefersMoreContrast) {
    s.ui.theme = Theme::HighContrast;  // a first start in a browser asked for more contrast
  }
  s.imgui.setAppearance(presentation::uiScale(s.ui.presentation), s.ui.theme);

  WindowSettings ws;
  ws.size = {s.settings.windowWidth, s.settings.windowHeight};
  ws.maximised = s.settings.maximised;
  WindowCallbacks callbacks;
  callbacks.onKey = [&s](const KeyEvent& e) { s.keys.push_back(e); };
  s.onDrop = [&s](const std::vector<std::string>& paths) { s.drops.insert(s.drops.end(), paths.begin(), paths.end()); };
  callbacks.onDrop = s.onDrop;
  callbacks.onContentScale = [&s](float scale) { s.imgui.setContentScale(scale); };
  std::string error;
  s.window = Window::create(ws, std::move(callbacks), &error);
  if (!s.window) {
    std::cerr << "lightlab: " << error << "\n";
    return false;
  }
  s.screenshots.setWake([w = s.window.get()] { w->wakeUp(); });
  if (s.windowToWake) {
    s.windowToWake->store(s.window.get());
  }
  gl::enableDebugOutput([](bool isError, const std::string& message) {
    if (isError) {
      std::cerr << "lightlab: GL: " << message << "\n";
    }
  });

  std::error_code ec;
  fs::create_directories(s.config.folder(), ec);
  if (!s.imgui.init(*s.window, ec ? fs::path() : s.config.imguiIniPath(), s.window->contentScale(), &error)) {
    std::cerr << "lightlab: " << error << "\n";
    return false;
  }
  if (ec) {
    startNotices.push_back(formatted(i18n::tr("Settings will not be kept: cannot create %s: %s"),
                                     s.config.folder().c_str(), ec.message().c_str()));
  }
  const double t = s.now();
  if (s.options.embed) {
    startNotices.clear();  // an embedded view shows the scene, not the viewer's housekeeping
  }
  for (const std::string& n : startNotices) {
    s.notices.info(n, t);
  }

  s.renderer = SceneRenderer::create(ShaderFileSource::fromEnvironment(), &error);
  s.shaderWatcher = ShaderWatcher(ShaderFileSource::fromEnvironment().folder());
  if (!s.renderer) {
    s.notices.error(formatted(i18n::tr("Shaders failed to build (fix them and press F5):\n%s"), error.c_str()), t);
  }

  // The scene (viewer/start_scene.hpp says in which order).
  StartText text = readStartText(s.options);
  bool opened = false;
  if (text.problem) {
    s.notices.error(*text.problem, t);
  } else if (text.lesson) {
    opened = s.openLesson(s.options.sceneTextOrigin, std::move(*text.lesson), false);
  } else if (text.scene) {
    s.setScene(text.scene->scene, text.scene->base, text.scene->name);
    opened = true;
  } else if (!s.options.sceneFile.empty()) {
    opened = s.openScene(s.options.sceneFile);
  }
  if (!opened && !text.problem) {
    std::vector<std::string> problems;
    if (auto last = lastSessionScene(s.config, s.settings, &problems)) {
      s.setScene(last->scene, last->base, last->name);
      opened = true;
    }
    for (const std::string& p : problems) {
      s.notices.error(p, t);
    }
  }
  if (!opened) {
    const SceneDocument::Opened fallback = defaultStartScene();
    s.setScene(fallback.scene, fallback.base, fallback.name);
  }
  s.doc.kept();

  if (!s.options.scriptFile.empty()) {
    if (auto commands = loadScript(s.options.scriptFile, &error)) {
      s.script = ScriptRunner(std::move(*commands), s.options.scriptFile);
    } else {
      s.notices.error(error, t);
    }
  }
  return true;
}

void ViewerApp::setAnimationExport(std::unique_ptr<AnimationExport> exporter) {
  m_state->animationExport = std::move(exporter);
  m_state->ui.platform.animationExport = m_state->animationExport != nullptr;
}

void ViewerApp::setExerciseGrading(std::unique_ptr<ExerciseGrading> grading) {
  m_state->exercise.setGrading(std::move(grading));
}

void ViewerApp::setInterruptFlag(const std::atomic<bool>* interrupted, std::atomic<Window*>* windowToWake) {
  m_state->interrupted = interrupted;
  m_state->windowToWake = windowToWake;
}

bool ViewerApp::update() {
  State& s = *m_state;
  s.window->waitEvents(s.timeout());
  if (s.interrupted && s.interrupted->load()) {
    s.window->requestClose();
  }
  if (const std::uint64_t events = s.window->eventCount(); events != s.seenEvents) {
    s.seenEvents = events;
    s.framesToDraw = std::max(s.framesToDraw, kFramesAfterInput);
  }
  std::vector<KeyEvent> keys;
  keys.swap(s.keys);
  for (const KeyEvent& e : keys) {
    s.onKey(e);
  }
  if (!s.drops.empty()) {
    std::vector<std::string> drops;
    drops.swap(s.drops);
    const std::string& chosen = fileToOpenOfDropped(drops);
    s.openScene(chosen);
    if (drops.size() > 1) {
      s.notices.info(formatted(i18n::trn("Dropped %zu file; opened %s", "Dropped %zu files; opened %s",
                                         static_cast<long>(drops.size())),
                               drops.size(), fs::path(chosen).filename().c_str()),
                     s.now());
    }
  }
  s.collectWrites();
  if (s.shaderWatcher.poll(s.now())) {
    s.reloadShaders(s.shaderWatcher.folder()->string());
    s.framesToDraw = std::max(s.framesToDraw, 1);
  }
  s.runScript();
  if (s.exercise.update(s.exerciseHands())) {
    s.framesToDraw = std::max(s.framesToDraw, 1);
  }
  s.autosave(false);
  s.describeView();
  if (s.window->shouldClose()) {
    return false;
  }
  if (s.screenshots.requested() || s.exporting() || s.notices.secondsToNextChange(s.now()) >= 0.0 ||
      s.detail.fullDetailDue(s.now())) {
    s.framesToDraw = std::max(s.framesToDraw, 1);
  }
  if (s.window->framebufferSize().empty()) {
    return true;  // minimised: nothing to draw into
  }
  if (s.framesToDraw > 0 || s.navigation.dragging()) {
    s.framesToDraw = std::max(0, s.framesToDraw - 1);
    s.frame();
    s.frameLog.frameDrawn();
    ++s.framesDrawn;
    // A large model's simplified copy starts once its first full frame is
    // on screen (the browser, which has no worker thread, builds it here).
    s.meshes.copyBuilder().frameShown();
  } else if (s.renderer) {
    // An idle frame: one lighting program the scene may need next (the other
    // model or shading, a light more...), compiled before a switch needs it.
    s.renderer->prepareProgramAhead();
  }
  return true;
}

std::uint64_t ViewerApp::framesDrawn() const {
  return m_state->framesDrawn;
}

void ViewerApp::saveState() {
  State& s = *m_state;
  if (!s.window || s.options.embed) {
    return;  // an embedded view must not change what the full page opens with
  }
  s.autosave(true);  // always keep the scene
  if (auto problem = s.exercise.keep()) {
    std::cerr << "lightlab: " << *problem << "\n";
  }
  const WindowSize size = s.window->restorableSize();
  if (!size.empty() && !s.window->maximised()) {
    s.settings.windowWidth = size.width;
    s.settings.windowHeight = size.height;
  }
  s.settings.maximised = s.window->maximised();
  uiToSettings(s.ui, s.settings);
  if (s.lesson.active()) {
    s.settings.sceneName = s.lesson.nameForNextStart();  // the step's scene reopens, without its lesson
  }

  s.settings.sceneFolder = s.doc.base().string();
  if (auto problem = s.config.saveSettings(s.settings)) {
    std::cerr << "lightlab: " << *problem << "\n";
  }
  std::string error;
  if (s.imgui.saveLayout(true, &error) && !error.empty()) {
    std::cerr << "lightlab: " << error << "\n";
  }
  s.platform.settings->written();
}

void ViewerApp::shutdown() {
  State& s = *m_state;
  if (!s.window) {
    return;
  }
  s.screenshots.finishAll();
  s.collectWrites();
  saveState();
  if (s.windowToWake) {
    s.windowToWake->store(nullptr);
  }
  s.sceneView.releaseGl();
  s.challengeView.releaseGl();
  s.exercise.releaseGl();
  s.teach.releaseGl();
  s.renderer.reset();
  s.imgui.shutdown();
  s.window.reset();
}

std::string languageGlyphsMissing() {
  return glyphsMissingFromFont(i18n::currentLanguageText());
}

}  // namespace lightlab
