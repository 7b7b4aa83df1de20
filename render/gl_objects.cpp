#include "quadsim/render/detail/gl_objects.hpp"

#include <array>
#include <cstdio>
#include <vector>

#include "quadsim/render/render_error.hpp"

namespace quadsim {
namespace {

GLuint compile(const std::string& label, GLenum stage, const char* source) {
  const GLuint shader = glCreateShader(stage);
  glShaderSource(shader, 1, &source, nullptr);
  glCompileShader(shader);
  GLint ok = GL_FALSE;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (ok != GL_TRUE) {
    std::array<char, 4096> log{};
    glGetShaderInfoLog(shader, static_cast<GLsizei>(log.size()), nullptr, log.data());
    glDeleteShader(shader);
    throw RenderError("GL: " + label + (stage == GL_VERTEX_SHADER ? " vertex" : " fragment") +
                      " shader does not compile: " + log.data());
  }
  return shader;
}

}  // namespace

GlBuffer make_buffer() {
  GLuint id = 0;
  glGenBuffers(1, &id);
  return GlBuffer(id);
}

GlVertexArray make_vertex_array() {
  GLuint id = 0;
  glGenVertexArrays(1, &id);
  return GlVertexArray(id);
}

GlTexture make_texture() {
  GLuint id = 0;
  glGenTextures(1, &id);
  return GlTexture(id);
}

GlProgram::GlProgram(const std::string& label, const char* vertex_source, const char* fragment_source)
    : name_(glCreateProgram()) {
  const GLuint vertex = compile(label, GL_VERTEX_SHADER, vertex_source);
  const GLuint fragment = compile(label, GL_FRAGMENT_SHADER, fragment_source);
  glAttachShader(name_.id(), vertex);
  glAttachShader(name_.id(), fragment);
  glLinkProgram(name_.id());
  // Flagged for deletion now; GL frees them with the program.
  glDeleteShader(vertex);
  glDeleteShader(fragment);
  GLint ok = GL_FALSE;
  glGetProgramiv(name_.id(), GL_LINK_STATUS, &ok);
  if (ok != GL_TRUE) {
    std::array<char, 4096> log{};
    glGetProgramInfoLog(name_.id(), static_cast<GLsizei>(log.size()), nullptr, log.data());
    throw RenderError("GL: " + label + " program does not link: " + log.data());
  }
}

void GpuMesh::draw() const {
  glBindVertexArray(vao.id());
  glDrawElements(GL_TRIANGLES, index_count, GL_UNSIGNED_INT, nullptr);
}

GpuMesh upload(const MeshPart& part) {
  std::vector<float> interleaved;
  interleaved.reserve(6 * part.positions_m.size());
  for (std::size_t i = 0; i < part.positions_m.size(); ++i) {
    const Eigen::Vector3f& p = part.positions_m[i];
    const Eigen::Vector3f& n = part.normals[i];
    interleaved.insert(interleaved.end(), {p.x(), p.y(), p.z(), n.x(), n.y(), n.z()});
  }
  GpuMesh mesh{make_vertex_array(), make_buffer(), make_buffer(), static_cast<GLsizei>(part.indices.size()), part.rgb,
               part.alpha};
  glBindVertexArray(mesh.vao.id());
  glBindBuffer(GL_ARRAY_BUFFER, mesh.vertices.id());
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(interleaved.size() * sizeof(float)), interleaved.data(),
               GL_STATIC_DRAW);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, mesh.indices.id());
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(part.indices.size() * sizeof(std::uint32_t)),
               part.indices.data(), GL_STATIC_DRAW);
  declare_position_normal_layout();
  glBindVertexArray(0);
  return mesh;
}

void declare_position_normal_layout() {
  constexpr GLsizei kStride = 6 * sizeof(float);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, kStride, nullptr);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, kStride, reinterpret_cast<const void*>(3 * sizeof(float)));
}

void check_gl(const char* what) {
  const GLenum error = glGetError();
  if (error == GL_NO_ERROR) return;
  std::array<char, 16> hex{};
  std::snprintf(hex.data(), hex.size(), "0x%04x", error);
  throw RenderError(std::string("GL error ") + hex.data() + " in " + what);
}

}  // namespace quadsim
