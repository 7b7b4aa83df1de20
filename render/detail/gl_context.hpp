#pragma once
// An off-screen OpenGL core-profile context from OSMesa (software llvmpipe: no display,
// no X server, no GPU). Rendering goes to framebuffer objects; the OSMesa buffer itself
// is a 1x1 placeholder that only exists because OSMesaMakeCurrent requires one.

#include <array>
#include <cstdint>

struct osmesa_context;

namespace quadsim {

class OsMesaContext {
 public:
  // Throws RenderError when OSMesa cannot give a core profile of at least 3.3.
  OsMesaContext();
  ~OsMesaContext();
  OsMesaContext(const OsMesaContext&) = delete;
  OsMesaContext& operator=(const OsMesaContext&) = delete;

  // Binds the context to the calling thread.
  void make_current();

 private:
  osmesa_context* context_ = nullptr;
  std::array<std::uint8_t, 4> placeholder_rgba_{};
};

}  // namespace quadsim
