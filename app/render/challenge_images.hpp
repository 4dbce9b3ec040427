#pragma once

#include "image/png_file.hpp"
#include "render/scene_renderer.hpp"

#include "lightlab/challenge.hpp"

#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

namespace lightlab {

/// What a challenge is scored with: the student's view and the target, both
/// drawn offscreen at the same size by the same renderer, without light
/// markers (a marker in the target would give the light's position away).
struct ChallengeImages {
  RgbaImage live;
  RgbaImage target;
  /// The share of pixels the hidden values reach (ChallengeScore::bestShare):
  /// 1 without a targetSet, else the answer's scene rendered and compared.
  double bestShare = 1.0;
  /// The scene's background as the 8-bit colour the images clear to: the
  /// score counts only pixels where either image shows something else.
  std::array<std::uint8_t, 3> background{};
};

/// The options both sides of a challenge are drawn with, on screen and offscreen.
RenderOptions challengeRenderOptions();

/// Renders `live` (the student's scene as it is) and its target at
/// width×height. Nullopt with `error` when the target is not a valid scene
/// or a framebuffer cannot be made. Needs a current context; leaves no
/// framebuffer bound.
std::optional<ChallengeImages> renderChallenge(SceneRenderer& renderer, const Scene& live, const Challenge& challenge,
                                               MeshLibrary& meshes, const std::filesystem::path& baseFolder, int width,
                                               int height, std::string* error);

/// The score of the live image against the target (compareImages within
/// 3/255) over the pixels where either shows an object: counting the
/// background, which always matches, would make any guess score high.
ChallengeScore scoreChallenge(const ChallengeImages& images);

}  // namespace lightlab
