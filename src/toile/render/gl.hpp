#pragma once
// The OpenGL 3.3 core API for the render module's sources (not part of its
// public headers). Prototypes, not a loader: libOpenGL (glvnd) exports every
// core entry point and forwards it to the current context's vendor.

#define GL_GLEXT_PROTOTYPES 1
#include <GL/glcorearb.h>

#include <string>

namespace toile::render {

/// Throws OutputError naming `what` and every pending GL error.
void check_gl(const std::string& what);

}  // namespace toile::render
