#include "render/offscreen_render.hpp"

#include "gl/framebuffer.hpp"
#include "gl/gl.hpp"

namespace lightlab {

std::optional<RgbaImage> renderOffscreen(SceneRenderer& renderer, const Scene& scene, MeshLibrary& meshes,
                                         const std::filesystem::path& baseFolder, int width, int height,
                                         const RenderOptions& options, RenderReport* report, std::string* error) {
  gl::Framebuffer target(width, height);
  if (!target.valid()) {
    GLint maxSize = 0;
    glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &maxSize);
    *error = "cannot create a " + std::to_string(width) + "x" + std::to_string(height) +
             " framebuffer (this GL allows up to " + std::to_string(maxSize) + " per side)";
    return std::nullopt;
  }
  target.bind();
  const Viewport viewport{width, height};
  const Camera camera = effectiveCamera(scene, meshes, baseFolder, viewport.aspect());
  RenderReport r = renderer.draw(scene, camera, meshes, baseFolder, viewport, options);
  if (report) {
    *report = std::move(r);
  }
  RgbaImage image{width, height, target.readRgba()};
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  return image;
}

}  // namespace lightlab
