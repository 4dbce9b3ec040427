#pragma once

#include <string>

namespace lightlab {

/// `lightlab export-webgl SCENE -o page.html` as parsed from the command line.
struct ExportWebglCommand {
  std::string input;   ///< a scene file, a LightLab PNG or builtin:ID
  std::string output;  ///< the page: a .html file
};

/// Writes the scene as one self-contained WebGL page (export/webgl_page.hpp),
/// whole or not at all (io/atomic_file). Prints the file written on stdout;
/// on a bad scene, a mesh that cannot be loaded or is over the page's size
/// limit, or a failed write, one message per problem on stderr naming the
/// file and the place, and nothing is written. Returns 0, or 1 on failure.
int runExportWebglCommand(const ExportWebglCommand& command);

}  // namespace lightlab
