#pragma once

#include "image/png_file.hpp"
#include "render/scene_renderer.hpp"

#include <functional>
#include <optional>
#include <string>

namespace lightlab {

/// Draws the scene into a new width×height framebuffer and reads it back
/// (top row first). The one path for headless renders and for screenshots at
/// a chosen size, so both give the same pixels. Needs a current context.
std::optional<RgbaImage> renderOffscreen(SceneRenderer& renderer, const Scene& scene, MeshLibrary& meshes,
                                         const std::filesystem::path& baseFolder, int width, int height,
                                         const RenderOptions& options, RenderReport* report, std::string* error);

/// Runs `draw` with a new width×height framebuffer bound and reads it back
/// (top row first): the same target for callers that draw more than one
/// scene into it (the viewer's split views in a screenshot at a chosen size).
std::optional<RgbaImage> drawOffscreen(int width, int height, const std::function<void(Viewport)>& draw,
                                       std::string* error);

}  // namespace lightlab
