#pragma once

#include <functional>
#include <memory>
#include <string>

namespace lightlab {

/// `lightlab export-webgl SCENE -o page.html` as parsed from the command line.
struct ExportWebglCommand {
  std::string input;   ///< a scene file, a LightLab PNG or builtin:ID
  std::string output;  ///< the page: a .html file
  /// --starter: an exercise (builtin:exercise-ID or a file) whose function the
  /// page leaves for the student, with a check of it; empty for none.
  std::string starter;
};

/// Makes a GL context current for as long as what it returns lives, or
/// returns nullptr with `*error` set. A starter's reference pixels are drawn
/// in it; main hands in the headless EGL context, a layer above this one.
using GlContextMaker = std::function<std::shared_ptr<void>(std::string* error)>;

/// Writes the scene as one self-contained WebGL page (export/webgl_page.hpp),
/// whole or not at all (io/atomic_file). Prints the file written on stdout;
/// on a bad scene, a mesh that cannot be loaded or is over the page's size
/// limit, or a failed write, one message per problem on stderr naming the
/// file and the place, and nothing is written. Returns 0, or 1 on failure.
/// A starter's exercise that cannot be read (unknown, or an invalid file) is
/// exit code 2, as `lightlab grade` has it; no GL context, 1.
int runExportWebglCommand(const ExportWebglCommand& command, const GlContextMaker& makeContext = {});

}  // namespace lightlab
