#pragma once

#include "image/png_file.hpp"
#include "render/scene_renderer.hpp"

#include <optional>
#include <string>

namespace lightlab {

/// Draws the scene into a new width×height framebuffer and reads it back
/// (top row first). The one path for headless renders and for screenshots at
/// a chosen size, so both give the same pixels. Needs a current context.
std::optional<RgbaImage> renderOffscreen(SceneRenderer& renderer, const Scene& scene, MeshLibrary& meshes,
                                         const std::filesystem::path& baseFolder, int width, int height,
                                         const RenderOptions& options, RenderReport* report, std::string* error);

}  // namespace lightlab
