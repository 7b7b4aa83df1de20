#include "quadsim/render/detail/gl_context.hpp"

#include <GL/osmesa.h>

#include <string>

#include "quadsim/render/detail/gl.hpp"
#include "quadsim/render/render_error.hpp"

namespace quadsim {
namespace {

constexpr int kMajor = 3;
constexpr int kMinor = 3;

}  // namespace

OsMesaContext::OsMesaContext() {
  const int attributes[] = {OSMESA_FORMAT,
                            OSMESA_RGBA,
                            OSMESA_DEPTH_BITS,
                            0,
                            OSMESA_STENCIL_BITS,
                            0,
                            OSMESA_PROFILE,
                            OSMESA_CORE_PROFILE,
                            OSMESA_CONTEXT_MAJOR_VERSION,
                            kMajor,
                            OSMESA_CONTEXT_MINOR_VERSION,
                            kMinor,
                            0};
  context_ = OSMesaCreateContextAttribs(attributes, nullptr);
  if (context_ == nullptr) {
    throw RenderError(
        "OSMesa: OSMesaCreateContextAttribs could not create an OpenGL " + std::to_string(kMajor) + "." +
        std::to_string(kMinor) +
        " core-profile context. Headless rendering needs Mesa's OSMesa with the llvmpipe driver "
        "(Debian: libosmesa6); check that it is installed and that LIBGL_ALWAYS_SOFTWARE/GALLIUM_DRIVER do not "
        "select a driver OSMesa lacks.");
  }
  make_current();
}

OsMesaContext::~OsMesaContext() { OSMesaDestroyContext(context_); }

void OsMesaContext::make_current() {
  if (!OSMesaMakeCurrent(context_, placeholder_rgba_.data(), GL_UNSIGNED_BYTE, 1, 1)) {
    throw RenderError("OSMesa: OSMesaMakeCurrent failed");
  }
}

}  // namespace quadsim
