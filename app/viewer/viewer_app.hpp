#pragma once

#include <string>

namespace lightlab {

struct ViewerOptions {
  std::string sceneFile;  ///< scene (.json) or LightLab PNG to open; empty: last scene or the default
};

/// Opens the interactive window and runs until it is closed. Returns the
/// process exit code.
int runViewer(const ViewerOptions& options);

}  // namespace lightlab
