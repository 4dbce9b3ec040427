#include "render/challenge_images.hpp"

#include "render/offscreen_render.hpp"

#include "lightlab/image_comparison.hpp"

namespace lightlab {

namespace {

std::optional<RgbaImage> render(SceneRenderer& renderer, const Scene& scene, MeshLibrary& meshes,
                                const std::filesystem::path& base, int width, int height, std::string* error) {
  return renderOffscreen(renderer, scene, meshes, base, width, height, challengeRenderOptions(), nullptr, error);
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
  ChallengeImages images{std::move(*liveImage), std::move(*targetImage), 1.0};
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
    images.bestShare = compareImages(answerImage->pixels, images.target.pixels, width, height).shareWithin();
  }
  return images;
}

ChallengeScore scoreChallenge(const ChallengeImages& images) {
  const ImageComparison c =
      compareImages(images.live.pixels, images.target.pixels, images.live.width, images.live.height);
  ChallengeScore score;
  score.shareWithin = c.shareWithin();
  score.meanDifference = c.meanDifference;
  score.bestShare = images.bestShare;
  return score;
}

}  // namespace lightlab
