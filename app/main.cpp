// lightlab: the interactive lighting explorer, and `lightlab render` for
// images without a window. This file only parses the command line.
// Without LIGHTLAB_WITH_VIEWER (the LIGHTLAB_GRADER_ONLY build, which the
// autograders install) it is `lightlab grade` alone.
#include "headless/grade_command.hpp"
#ifdef LIGHTLAB_WITH_VIEWER
#include "export/export_webgl_command.hpp"
#include "headless/egl_context.hpp"
#include "headless/render_command.hpp"
#include "viewer/viewer_app.hpp"
#endif

#include <CLI/CLI.hpp>

#include <filesystem>
#include <iostream>

#ifndef LIGHTLAB_VERSION
#define LIGHTLAB_VERSION "0.0.0"
#endif

int main(int argc, char** argv) {
#ifdef LIGHTLAB_WITH_VIEWER
  CLI::App app{
      "LightLab: an interactive explorer of Phong and Blinn-Phong lighting for teaching.\n"
      "With no subcommand it opens the viewer window (on SCENE if given).",
      "lightlab"};
#else
  CLI::App app{"LightLab's grader alone (built with LIGHTLAB_GRADER_ONLY): `lightlab grade` and nothing else.",
               "lightlab"};
  app.require_subcommand(1);
#endif
  app.set_version_flag("--version", "lightlab " LIGHTLAB_VERSION);

#ifdef LIGHTLAB_WITH_VIEWER
  lightlab::ViewerOptions viewer;
  const CLI::Validator sceneInput(
      [](std::string& text) {
        std::error_code ec;
        return text.starts_with("builtin:") || std::filesystem::exists(text, ec) ? std::string()
                                                                                 : "File does not exist: " + text;
      },
      "FILE|builtin:ID");
  app.add_option("scene", viewer.sceneFile, "Scene file (.json), a PNG that LightLab saved, or builtin:ID")
      ->check(sceneInput);
  app.add_option("--script", viewer.scriptFile,
                 "Run viewer commands from FILE once the window is up (key F12, set PATH=VALUE, open FILE, "
                 "frames N, sleep S, quit; see app/viewer/script.hpp)")
      ->check(CLI::ExistingFile);

  lightlab::RenderCommand render;
  CLI::App* renderApp =
      app.add_subcommand("render", "Render scenes to PNG with no window and no display (EGL surfaceless)");
  renderApp->add_option("scenes", render.inputs, "Scene files (.json) or LightLab PNGs")->required();
  renderApp
      ->add_option("-o,--output", render.output,
                   "Output .png file, or a folder for several images (an animation: .mp4, .webm, .gif or a folder)")
      ->required();
  renderApp->add_option("--width", render.width, "Image width in pixels")->capture_default_str();
  renderApp->add_option("--height", render.height, "Image height in pixels")->capture_default_str();
  renderApp->add_option("--set", render.sets, "Override a scene value, e.g. objects[0].material.shininess=128")
      ->take_all();
  renderApp->add_option("--sweep", render.sweep,
                        "One image per value, e.g. objects[0].material.shininess=1,10,100 (named after the value)");
  renderApp->add_flag("--light-markers", render.lightMarkers, "Draw point lights as small spheres, as the viewer does");
  renderApp->add_flag("--labels", render.labels,
                      "Write each object's exponent under it (α for Phong, e for Blinn-Phong), as the viewer "
                      "labels the shininess sweep: for handouts");
  renderApp->add_option("--animate", render.animate,
                        "An animation instead of a still: KEY=FROM..TO[:log] steps a --set key path from FROM to "
                        "TO over the frames (:log in equal ratios, for α), e.g. "
                        "'objects[0].material.shininess=1..1000:log'; several run together. -o names a .mp4 "
                        "(H.264), .webm (VP9), .gif or a folder (numbered PNGs)");
  renderApp->add_option("--orbit", render.orbit,
                        "Animate light:K once around the objects' centre at its height and distance, or the camera "
                        "once around its target");
  renderApp->add_option("--frames", render.frames, "Frames in an animation (default 60)");
  renderApp->add_option("--fps", render.fps, "Frames per second of an animation (default 30)");
  renderApp->add_flag("-v,--verbose", render.verbose, "Print the GL renderer in use");
  renderApp->add_option("--lang", render.language,
                        "A lesson's handout in this language: es, de, zh_CN (also es_ES, zh), pseudo or en "
                        "(default en; the locale is not read): its page, its steps' texts, the labels' words");

  lightlab::ExportWebglCommand exportWebgl;
  CLI::App* exportWebglApp = app.add_subcommand(
      "export-webgl", "Write the scene as one self-contained WebGL page (shaders, matrices and meshes inside)");
  exportWebglApp->add_option("scene", exportWebgl.input, "Scene file (.json), a LightLab PNG or builtin:ID")
      ->required()
      ->check(sceneInput);
  exportWebglApp->add_option("-o,--output", exportWebgl.output, "Output .html file")->required();
  exportWebglApp->add_option("--starter", exportWebgl.starter,
                             "builtin:exercise-ID or an exercise file (.json): the page leaves the exercise's function "
                             "to write (its stub and a TODO) and checks it against the exercise's test scenes");
#endif

  lightlab::GradeCommand grade;
  CLI::App* gradeApp = app.add_subcommand(
      "grade", "Grade a student's shader function against an exercise's hidden test scenes (no display needed)");
  gradeApp->add_option("exercise", grade.exercise, "builtin:exercise-ID or an exercise file (.json)")->required();
  gradeApp
      ->add_option("student", grade.student,
                   "The student's GLSL file: the exercise's function (with --format csv: a folder of them)")
      ->required();
  gradeApp->add_option("--format", grade.format,
                       "text (default), json, gradescope, prairielearn, coderunner, or csv (a folder: one row "
                       "per .glsl file); see docs/grading-formats.md");
  gradeApp->add_flag("--json", grade.json, "The same as --format json");
  gradeApp->add_option("-o,--output", grade.output,
                       "Write the result into FILE (whole or not at all; missing folders are made) instead of stdout");
  gradeApp->add_option("-j,--jobs", grade.jobs, "With --format csv: submissions graded at once")->capture_default_str();
  gradeApp
      ->add_option("--time-limit", grade.timeLimit, "Seconds one submission's grading may take before it is stopped")
      ->capture_default_str();

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return 2;  // bad usage, as documented; CLI11's own codes are larger
  }

  if (gradeApp->parsed()) {
    return lightlab::runGradeCommand(grade);
  }
#ifdef LIGHTLAB_WITH_VIEWER
  if (renderApp->parsed()) {
    return lightlab::runRenderCommand(render);
  }
  if (exportWebglApp->parsed()) {
    return lightlab::runExportWebglCommand(exportWebgl, [](std::string* error) -> std::shared_ptr<void> {
      return lightlab::HeadlessContext::create(error);
    });
  }
  return lightlab::runViewer(viewer);
#else
  return 2;  // unreachable: require_subcommand(1) leaves only `grade`
#endif
}
