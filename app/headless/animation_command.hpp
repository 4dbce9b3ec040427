#pragma once

#include "headless/render_command.hpp"

namespace lightlab {

/// `lightlab render SCENE --animate 'KEY=FROM..TO[:log]' ... --orbit light:K|camera
/// --frames N --fps F -o OUT`: one animation of N frames, each the still of
/// its values (through StillRenderer, as stills are), written by
/// video/animation_writer. Every frame's scene is built as `--set`
/// overrides and validated before anything is rendered or written, so a
/// value outside its parameter's limits fails with its key path and leaves
/// nothing behind. Exit codes: 0 written; 2 bad usage (a malformed
/// --animate or --orbit, --frames/--fps without an animation, more than one
/// scene, --sweep beside --animate); 1 a bad value or frame count or fps, an
/// unknown output format, a bad scene, or a failed write.
int runAnimationCommand(const RenderCommand& command);

}  // namespace lightlab
