#include "viewer/viewer_app.hpp"

#include <iostream>

namespace lightlab {

int runViewer(const ViewerOptions&) {
  std::cerr << "lightlab: the viewer window is not built yet; use 'lightlab render'\n";
  return 1;
}

}  // namespace lightlab
