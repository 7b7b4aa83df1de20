#pragma once
// OpenGL entry points. Debian 12's libOSMesa exports every core GL function itself, so
// the prototypes from glcorearb.h link directly against it: no loader library and no
// OSMesaGetProcAddress table (verified with Mesa 22.3 llvmpipe, core profile 4.5).

#define GL_GLEXT_PROTOTYPES 1
#include <GL/glcorearb.h>
