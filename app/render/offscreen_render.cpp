#include "render/offscreen_render.hpp"

#include "gl/framebuffer.hpp"
#include "gl/gl.hpp"

namespace lightlab {

std::optional<RgbaImage> drawOffscreen(int width, int height, const std::function<void(Viewport)>& draw,
                                       std::string* error) {
  gl::Framebuffer target(width, height);
  if (!target.valid()) {
    GLint maxSize = 0;
    glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &maxSize);
    *error = "cannot create a " + std::to_string(width) + "x" + std::to_string(height) +
             " framebuffer (this GL allows up to " + std::to_string(maxSize) + " per side)";
    return std::nullopt;
  }
  target.bind();
  draw(Viewport{width, height});
  RgbaImage image{width, height, target.readRgba()};
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  return image;
}

std::optional<RgbaImage> renderOffscreen(SceneRenderer& renderer, const Scene& scene, MeshLibrary& meshes,
                                         const std::filesystem::path& baseFolder, int width, int height,
                                         const RenderOptions& options, RenderReport* report, std::string* error) {
  return drawOffscreen(
      width, height,
      [&](Viewport viewport) {
        const Camera camera = effectiveCamera(scene, meshes, baseFolder, viewport.aspect());
        RenderReport r = renderer.draw(scene, camera, meshes, baseFolder, viewport, options);
        if (report) {
          *report = std::move(r);
        }
      },
      error);
}

}  // namespace lightlab
