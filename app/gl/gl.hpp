#pragma once

// The one include of the GL API. Only app/gl/ and the .cpp files that issue
// GL calls include this; no header outside app/gl/ does.
//
// The desktop loads OpenGL 3.3 core through libepoxy; the browser build
// (Emscripten, WebGL2) links OpenGL ES 3.0 directly. The code is written to
// the subset the two share; LIGHTLAB_GL_ES marks the few places that differ
// (no KHR_debug, the shaders' #version line).
#ifdef __EMSCRIPTEN__
#include <GLES3/gl3.h>
#define LIGHTLAB_GL_ES 1
#else
#include <epoxy/gl.h>
#endif
