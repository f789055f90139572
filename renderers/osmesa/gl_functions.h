// Table of the OpenGL 3.3 core entry points the rasterizer uses, loaded through a context's
// GetProcAddress (OSMesaGetProcAddress today; eglGetProcAddress for a later EGL backend).
// Internal to renderers/osmesa: not part of the public renderer API.
//
// Why a table instead of calling gl* symbols directly: a process that also links libGL (VTK in the
// PCL peer test, for instance) would resolve gl* to GLVND's dispatch, which knows nothing about the
// OSMesa context. Entry points fetched from OSMesaGetProcAddress always dispatch through Mesa.
#pragma once

#include <GL/glcorearb.h>

#include <string>

#include "datasets/core/status.h"

namespace perceptbench::gl {

// GL 1.1 prototypes: <GL/gl.h> (included by <GL/osmesa.h>) defines GL_VERSION_1_1, which makes
// glcorearb.h skip these typedefs, so they are declared here under our own names.
typedef void(APIENTRYP BindTextureProc)(GLenum target, GLuint texture);
typedef void(APIENTRYP DeleteTexturesProc)(GLsizei n, const GLuint* textures);
typedef void(APIENTRYP GenTexturesProc)(GLsizei n, GLuint* textures);
typedef void(APIENTRYP DrawElementsProc)(GLenum mode, GLsizei count, GLenum type, const void* indices);

// X(name, PFN type): every function is required unless listed in PB_GL_OPTIONAL_FUNCTIONS.
#define PB_GL_REQUIRED_FUNCTIONS(X)                               \
  X(GetString, PFNGLGETSTRINGPROC)                                \
  X(GetIntegerv, PFNGLGETINTEGERVPROC)                            \
  X(GetError, PFNGLGETERRORPROC)                                  \
  X(Enable, PFNGLENABLEPROC)                                      \
  X(Disable, PFNGLDISABLEPROC)                                    \
  X(CullFace, PFNGLCULLFACEPROC)                                  \
  X(Viewport, PFNGLVIEWPORTPROC)                                  \
  X(Scissor, PFNGLSCISSORPROC)                                    \
  X(DepthFunc, PFNGLDEPTHFUNCPROC)                                \
  X(DepthMask, PFNGLDEPTHMASKPROC)                                \
  X(ClearBufferfv, PFNGLCLEARBUFFERFVPROC)                        \
  X(ClearBufferuiv, PFNGLCLEARBUFFERUIVPROC)                      \
  X(ReadBuffer, PFNGLREADBUFFERPROC)                              \
  X(ReadPixels, PFNGLREADPIXELSPROC)                              \
  X(PixelStorei, PFNGLPIXELSTOREIPROC)                            \
  X(Finish, PFNGLFINISHPROC)                                      \
  X(GenFramebuffers, PFNGLGENFRAMEBUFFERSPROC)                    \
  X(DeleteFramebuffers, PFNGLDELETEFRAMEBUFFERSPROC)              \
  X(BindFramebuffer, PFNGLBINDFRAMEBUFFERPROC)                    \
  X(FramebufferRenderbuffer, PFNGLFRAMEBUFFERRENDERBUFFERPROC)    \
  X(CheckFramebufferStatus, PFNGLCHECKFRAMEBUFFERSTATUSPROC)      \
  X(DrawBuffers, PFNGLDRAWBUFFERSPROC)                            \
  X(GenRenderbuffers, PFNGLGENRENDERBUFFERSPROC)                  \
  X(DeleteRenderbuffers, PFNGLDELETERENDERBUFFERSPROC)            \
  X(BindRenderbuffer, PFNGLBINDRENDERBUFFERPROC)                  \
  X(RenderbufferStorage, PFNGLRENDERBUFFERSTORAGEPROC)            \
  X(GenBuffers, PFNGLGENBUFFERSPROC)                              \
  X(DeleteBuffers, PFNGLDELETEBUFFERSPROC)                        \
  X(BindBuffer, PFNGLBINDBUFFERPROC)                              \
  X(BufferData, PFNGLBUFFERDATAPROC)                              \
  X(BufferSubData, PFNGLBUFFERSUBDATAPROC)                        \
  X(BindBufferBase, PFNGLBINDBUFFERBASEPROC)                      \
  X(GetUniformBlockIndex, PFNGLGETUNIFORMBLOCKINDEXPROC)          \
  X(UniformBlockBinding, PFNGLUNIFORMBLOCKBINDINGPROC)            \
  X(GenVertexArrays, PFNGLGENVERTEXARRAYSPROC)                    \
  X(DeleteVertexArrays, PFNGLDELETEVERTEXARRAYSPROC)              \
  X(BindVertexArray, PFNGLBINDVERTEXARRAYPROC)                    \
  X(EnableVertexAttribArray, PFNGLENABLEVERTEXATTRIBARRAYPROC)    \
  X(VertexAttribPointer, PFNGLVERTEXATTRIBPOINTERPROC)            \
  X(GenTextures, GenTexturesProc)                            \
  X(DeleteTextures, DeleteTexturesProc)                      \
  X(BindTexture, BindTextureProc)                            \
  X(ActiveTexture, PFNGLACTIVETEXTUREPROC)                        \
  X(TexImage2D, PFNGLTEXIMAGE2DPROC)                              \
  X(TexParameteri, PFNGLTEXPARAMETERIPROC)                        \
  X(TexParameterf, PFNGLTEXPARAMETERFPROC)                        \
  X(GetStringi, PFNGLGETSTRINGIPROC)                              \
  X(GetFloatv, PFNGLGETFLOATVPROC)                                \
  X(GenerateMipmap, PFNGLGENERATEMIPMAPPROC)                      \
  X(CreateShader, PFNGLCREATESHADERPROC)                          \
  X(ShaderSource, PFNGLSHADERSOURCEPROC)                          \
  X(CompileShader, PFNGLCOMPILESHADERPROC)                        \
  X(GetShaderiv, PFNGLGETSHADERIVPROC)                            \
  X(GetShaderInfoLog, PFNGLGETSHADERINFOLOGPROC)                  \
  X(DeleteShader, PFNGLDELETESHADERPROC)                          \
  X(CreateProgram, PFNGLCREATEPROGRAMPROC)                        \
  X(AttachShader, PFNGLATTACHSHADERPROC)                          \
  X(LinkProgram, PFNGLLINKPROGRAMPROC)                            \
  X(GetProgramiv, PFNGLGETPROGRAMIVPROC)                          \
  X(GetProgramInfoLog, PFNGLGETPROGRAMINFOLOGPROC)                \
  X(DeleteProgram, PFNGLDELETEPROGRAMPROC)                        \
  X(UseProgram, PFNGLUSEPROGRAMPROC)                              \
  X(GetUniformLocation, PFNGLGETUNIFORMLOCATIONPROC)              \
  X(Uniform1i, PFNGLUNIFORM1IPROC)                                \
  X(Uniform2i, PFNGLUNIFORM2IPROC)                                \
  X(Uniform1ui, PFNGLUNIFORM1UIPROC)                              \
  X(Uniform1f, PFNGLUNIFORM1FPROC)                                \
  X(Uniform3f, PFNGLUNIFORM3FPROC)                                \
  X(Uniform4f, PFNGLUNIFORM4FPROC)                                \
  X(UniformMatrix3fv, PFNGLUNIFORMMATRIX3FVPROC)                  \
  X(UniformMatrix4fv, PFNGLUNIFORMMATRIX4FVPROC)                  \
  X(DrawElements, DrawElementsProc)                               \
  X(DrawElementsInstanced, PFNGLDRAWELEMENTSINSTANCEDPROC)        \
  X(MultiDrawElements, PFNGLMULTIDRAWELEMENTSPROC)

// GL 4.5 / ARB_clip_control: enables reversed-z depth testing (better precision far away).
#define PB_GL_OPTIONAL_FUNCTIONS(X) X(ClipControl, PFNGLCLIPCONTROLPROC)

/// Loaded entry points. Members are named like the GL function without the "gl" prefix.
struct Functions {
#define PB_GL_DECLARE_(name, type) type name = nullptr;
  PB_GL_REQUIRED_FUNCTIONS(PB_GL_DECLARE_)
  PB_GL_OPTIONAL_FUNCTIONS(PB_GL_DECLARE_)
#undef PB_GL_DECLARE_
};

/// Resolves a GL function by name ("glGetString"); returns nullptr when unknown.
using ProcLoader = void* (*)(const char* name);

/// Loads every entry point; Unavailable naming the first required function that is missing.
Result<Functions> LoadFunctions(ProcLoader loader);

/// "GL_INVALID_ENUM", ... for a glGetError code.
const char* ErrorName(GLenum error);

/// GL_MAX_TEXTURE_MAX_ANISOTROPY (0x84FF) when GL_EXT_texture_filter_anisotropic is listed or the GL
/// is 4.6 (where it is core), else 1 (isotropic only). `version` = major * 10 + minor.
float QueryMaxAnisotropy(const Functions& gl, int version);

}  // namespace perceptbench::gl
