#pragma once

// The one include of the GL loader. Only app/gl/ and the .cpp files that
// issue GL calls include this; no header outside app/gl/ does.
#include <epoxy/gl.h>
