#pragma once

// The window's own framebuffer (GL's framebuffer 0): what the viewer draws
// the panels into and copies its 3D view onto. Kept here so that the viewer
// issues no GL call of its own.

#include "gl/framebuffer.hpp"

#include <cstdint>
#include <vector>

namespace lightlab::gl {

/// Binds the window's framebuffer with a viewport over all of it and clears
/// it to the colour.
void clearWindow(int width, int height, float red, float green, float blue);

/// Copies `source` into the window's framebuffer with its top-left corner at
/// (`left`, `top`) in window pixels (rows counted from the top, as ImGui
/// does), then leaves the window's framebuffer bound with a full viewport.
void copyToWindow(const Framebuffer& source, int left, int top, int windowWidth, int windowHeight);

/// Binds the window's framebuffer with a viewport over all of it.
void bindWindow(int width, int height);

/// The window's back buffer as drawn so far this frame, RGBA8, top row first.
std::vector<std::uint8_t> readWindow(int width, int height);

}  // namespace lightlab::gl
