#pragma once

#include "ui/ui_state.hpp"

#include <string>
#include <vector>

namespace lightlab {

/// Messages shown over the 3D view: information fades after a few seconds,
/// errors stay until closed. Also printed to stderr, so a script or a
/// terminal sees them too.
class Notices {
 public:
  void info(std::string text, double now);
  void error(std::string text, double now);

  /// Draws them at the bottom of `view`; drops the expired ones.
  void draw(const ViewRect& view, double now);

  /// Seconds until the next change to show (a fade step or an expiry);
  /// negative when nothing will change by itself.
  double secondsToNextChange(double now) const;

 private:
  struct Notice {
    std::string text;
    bool isError = false;
    double shownAt = 0.0;
    int id = 0;
  };
  std::vector<Notice> m_notices;
  int m_nextId = 0;
};

}  // namespace lightlab
