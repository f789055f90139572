#include "renderers/osmesa/gl_functions.h"

#include <algorithm>
#include <cstring>

namespace perceptbench::gl {

Result<Functions> LoadFunctions(ProcLoader loader) {
  Functions f;
#define PB_GL_LOAD_REQUIRED_(name, type)                                   \
  f.name = reinterpret_cast<type>(loader("gl" #name));                     \
  if (f.name == nullptr) return Unavailable("OpenGL entry point gl" #name " not found");
  PB_GL_REQUIRED_FUNCTIONS(PB_GL_LOAD_REQUIRED_)
#undef PB_GL_LOAD_REQUIRED_
#define PB_GL_LOAD_OPTIONAL_(name, type) f.name = reinterpret_cast<type>(loader("gl" #name));
  PB_GL_OPTIONAL_FUNCTIONS(PB_GL_LOAD_OPTIONAL_)
#undef PB_GL_LOAD_OPTIONAL_
  return f;
}

const char* ErrorName(GLenum e) {
  switch (e) {
    case GL_INVALID_ENUM: return "GL_INVALID_ENUM";
    case GL_INVALID_VALUE: return "GL_INVALID_VALUE";
    case GL_INVALID_OPERATION: return "GL_INVALID_OPERATION";
    case GL_INVALID_FRAMEBUFFER_OPERATION: return "GL_INVALID_FRAMEBUFFER_OPERATION";
    case GL_OUT_OF_MEMORY: return "GL_OUT_OF_MEMORY";
    default: return "unknown GL error";
  }
}

float QueryMaxAnisotropy(const Functions& gl, int version) {
  bool listed = version >= 46;
  GLint count = 0;
  gl.GetIntegerv(GL_NUM_EXTENSIONS, &count);
  for (GLint i = 0; i < count && !listed; ++i) {
    const auto* name = reinterpret_cast<const char*>(gl.GetStringi(GL_EXTENSIONS, GLuint(i)));
    listed = name != nullptr && std::strcmp(name, "GL_EXT_texture_filter_anisotropic") == 0;
  }
  if (!listed) return 1.0f;
  GLfloat max_anisotropy = 1.0f;
  gl.GetFloatv(0x84FF, &max_anisotropy);
  return std::max(1.0f, max_anisotropy);
}

}  // namespace perceptbench::gl
