#include "renderers/osmesa/gl_functions.h"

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

}  // namespace perceptbench::gl
