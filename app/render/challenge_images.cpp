#include "render/challenge_images.hpp"

#include "render/offscreen_render.hpp"

#include "lightlab/image_comparison.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <vector>

namespace lightlab {

namespace {

std::optional<RgbaImage> render(SceneRenderer& renderer, const Scene& scene, MeshLibrary& meshes,
                                const std::filesystem::path& base, int width, int height, std::string* error) {
  return renderOffscreen(renderer, scene, meshes, base, width, height, challengeRenderOptions(), nullptr, error);
}

// The background's 8-bit colour, as the clear writes it.
std::array<std::uint8_t, 3> backgroundBytes(const glm::vec3& background) {
  std::array<std::uint8_t, 3> bytes{};
  for (int c = 0; c < 3; ++c) {
    bytes[static_cast<std::size_t>(c)] =
        static_cast<std::uint8_t>(std::lround(std::clamp(background[c], 0.0f, 1.0f) * 255.0f));
  }
  return bytes;
}

// 1 where `a` or `b` shows something other than the background (within
// 1/255, the clear's rounding), 0 where both show the background.
std::vector<std::uint8_t> shownMask(const RgbaImage& a, const RgbaImage& b, const std::array<std::uint8_t, 3>& bg) {
  const std::size_t count = a.pixels.size() / 4;
  std::vector<std::uint8_t> mask(count, 0);
  const auto isBackground = [&](const RgbaImage& image, std::size_t i) {
    for (std::size_t c = 0; c < 3; ++c) {
      if (std::abs(int{image.pixels[i * 4 + c]} - int{bg[c]}) > 1) {
        return false;
      }
    }
    return true;
  };
  for (std::size_t i = 0; i < count && i * 4 < b.pixels.size(); ++i) {
    mask[i] = isBackground(a, i) && isBackground(b, i) ? 0 : 1;
  }
  return mask;
}

}  // namespace

RenderOptions challengeRenderOptions() {
  return RenderOptions{};  // the plain equation, no markers
}

std::optional<ChallengeImages> renderChallenge(SceneRenderer& renderer, const Scene& live, const Challenge& challenge,
                                               MeshLibrary& meshes, const std::filesystem::path& baseFolder, int width,
                                               int height, std::string* error) {
  const SceneParseResult target = challengeTarget(live, challenge);
  if (!target.ok()) {
    *error = "the challenge's target is not a valid scene:\n" + target.describe();
    return std::nullopt;
  }
  auto targetImage = render(renderer, *target.scene, meshes, baseFolder, width, height, error);
  auto liveImage = targetImage ? render(renderer, live, meshes, baseFolder, width, height, error) : std::nullopt;
  if (!liveImage) {
    return std::nullopt;
  }
  ChallengeImages images{std::move(*liveImage), std::move(*targetImage), 1.0, backgroundBytes(live.background)};
  if (!challenge.targetSet.empty()) {
    const SceneParseResult answer = challengeAnswer(live, challenge);
    if (!answer.ok()) {
      *error = "the challenge's answer is not a valid scene:\n" + answer.describe();
      return std::nullopt;
    }
    const auto answerImage = render(renderer, *answer.scene, meshes, baseFolder, width, height, error);
    if (!answerImage) {
      return std::nullopt;
    }
    images.bestShare = compareImages(answerImage->pixels, images.target.pixels, width, height, kImageTolerance,
                                     shownMask(*answerImage, images.target, images.background))
                           .shareWithin();
  }
  return images;
}

ChallengeScore scoreChallenge(const ChallengeImages& images) {
  const ImageComparison c =
      compareImages(images.live.pixels, images.target.pixels, images.live.width, images.live.height, kImageTolerance,
                    shownMask(images.live, images.target, images.background));
  ChallengeScore score;
  score.shareWithin = c.shareWithin();
  score.meanDifference = c.meanDifference;
  score.bestShare = images.bestShare;
  return score;
}

}  // namespace lightlab
