#pragma once

#include "ui/ui_state.hpp"

#include "lightlab/challenge.hpp"
#include "lightlab/scene.hpp"

#include <optional>
#include <string>

namespace lightlab {

// A challenge on screen ("match the target"): in place of the usual
// sidebar, a column with only the challenge's parameters (so it is obvious
// that nothing else is to be moved), the score, Matched!, Reveal; and the
// captions over the view's two halves ("Target" | "Yours").

/// What the panel shows besides the scene: kept by the viewer's
/// ChallengeView, which measures the score.
struct ChallengePanelState {
  bool revealed = false;
  std::optional<ChallengeScore> score;  ///< none until first measured
  std::string problem;                  ///< why there is no score (a target that cannot be drawn)
};

/// The column at the left under the menu bar (`top`); returns its width.
/// `changed` is set when a parameter moved (the scene changed).
float challengePanel(Scene& scene, const Challenge& challenge, ChallengePanelState& state, bool presentation, float top,
                     bool* changed);

/// "Target" over the left half of `view`, "Yours" over the right (with
/// Matched! once matched), and the line between them.
void challengeCaptions(const ViewRect& view, const ChallengePanelState& state);

}  // namespace lightlab
