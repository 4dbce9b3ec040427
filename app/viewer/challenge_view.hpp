#pragma once

#include "gl/framebuffer.hpp"
#include "ui/challenge_panel.hpp"
#include "ui/ui_state.hpp"
#include "window/window.hpp"

#include "lightlab/challenge.hpp"
#include "lightlab/scene.hpp"

#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>

namespace lightlab {

class MeshLibrary;
class Notices;
class SceneRenderer;

/// A challenge step in the 3D view: the view's rectangle in two halves of
/// the same size, the target on the left (the student's scene with the
/// hidden values, render/challenge_images) and the student's scene on the
/// right, both drawn by the same renderer without light markers. The score
/// is measured again (offscreen, at the half's size) only when the scene,
/// the challenge or the size changed, never every frame. When
/// LIGHTLAB_CHALLENGE_LOG names a file, each measurement appends a line
/// "share mean best matched" to it (for the e2e test).
class ChallengeView {
 public:
  ChallengeView();

  /// What the challenge panel shows (the score, Reveal).
  ChallengePanelState& panel() { return m_panel; }

  /// Clears the window and draws the two halves into `view` (window
  /// coordinates); measures the score when something changed.
  void draw(SceneRenderer* renderer, const Scene& live, const Challenge& challenge, MeshLibrary& meshes,
            const std::filesystem::path& base, const ViewRect& view, WindowSize framebuffer, WindowSize windowSize,
            Notices& notices, double now);

  /// Frees the GL objects; call while the context is current.
  void releaseGl() {
    m_left = gl::Framebuffer();
    m_right = gl::Framebuffer();
  }

 private:
  void measure(SceneRenderer& renderer, const Scene& live, const Challenge& challenge, MeshLibrary& meshes,
               const std::filesystem::path& base, int width, int height);

  gl::Framebuffer m_left;                // the target, at the half's size
  gl::Framebuffer m_right;               // the student's view
  std::optional<Challenge> m_challenge;  // the one the state below is for
  std::optional<Scene> m_live;           // the student's scene the target and score are for
  std::optional<Scene> m_target;
  int m_width = 0;
  int m_height = 0;
  ChallengePanelState m_panel;
  struct Close {
    void operator()(std::FILE* f) const { std::fclose(f); }
  };
  std::unique_ptr<std::FILE, Close> m_log;
};

}  // namespace lightlab
