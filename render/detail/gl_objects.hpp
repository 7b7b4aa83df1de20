#pragma once
// Move-only owners of GL object names, shader programs and uploaded meshes. They must be
// destroyed while their context is current (Renderer guarantees it).

#include <Eigen/Core>
#include <string>
#include <utility>

#include "quadsim/render/detail/gl.hpp"
#include "quadsim/world/mesh.hpp"

namespace quadsim {

template <void (*Delete)(GLuint)>
class GlName {
 public:
  GlName() = default;
  explicit GlName(GLuint id) : id_(id) {}
  ~GlName() {
    if (id_ != 0) Delete(id_);
  }
  GlName(GlName&& other) noexcept : id_(std::exchange(other.id_, 0)) {}
  GlName& operator=(GlName&& other) noexcept {
    std::swap(id_, other.id_);
    return *this;
  }
  GLuint id() const { return id_; }

 private:
  GLuint id_ = 0;
};

namespace gl_delete {
inline void buffer(GLuint id) { glDeleteBuffers(1, &id); }
inline void vertex_array(GLuint id) { glDeleteVertexArrays(1, &id); }
inline void texture(GLuint id) { glDeleteTextures(1, &id); }
inline void framebuffer(GLuint id) { glDeleteFramebuffers(1, &id); }
inline void renderbuffer(GLuint id) { glDeleteRenderbuffers(1, &id); }
inline void program(GLuint id) { glDeleteProgram(id); }
}  // namespace gl_delete

using GlBuffer = GlName<gl_delete::buffer>;
using GlVertexArray = GlName<gl_delete::vertex_array>;
using GlTexture = GlName<gl_delete::texture>;
using GlFramebuffer = GlName<gl_delete::framebuffer>;
using GlRenderbuffer = GlName<gl_delete::renderbuffer>;

GlBuffer make_buffer();
GlVertexArray make_vertex_array();
GlTexture make_texture();

// A linked program; uniform locations are looked up by name (and cached by GL).
class GlProgram {
 public:
  // Throws RenderError with the compiler's log, naming `label`.
  GlProgram(const std::string& label, const char* vertex_source, const char* fragment_source);
  void use() const { glUseProgram(name_.id()); }
  GLint uniform(const char* name) const { return glGetUniformLocation(name_.id(), name); }

 private:
  GlName<gl_delete::program> name_;
};

// Interleaved position (location 0) and normal (location 1), indexed triangles.
struct GpuMesh {
  GlVertexArray vao;
  GlBuffer vertices;
  GlBuffer indices;
  GLsizei index_count = 0;
  Eigen::Vector3f rgb{0.7f, 0.7f, 0.7f};
  float alpha = 1.0f;

  void draw() const;
};

GpuMesh upload(const MeshPart& part);

// Declares the GpuMesh vertex layout for the buffer bound to GL_ARRAY_BUFFER, in the
// bound vertex array (also used by the renderer's streamed trail ribbon).
void declare_position_normal_layout();

// Throws RenderError naming `what` if GL recorded an error.
void check_gl(const char* what);

}  // namespace quadsim
