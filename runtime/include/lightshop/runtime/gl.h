#pragma once
// OpenGL entry points, loaded through the current backend's getProcAddress (EGL, OSMesa, GLFW).
// Nothing calls gl* symbols directly: with GLVND's libOpenGL and libOSMesa in one process, direct
// calls reach the wrong dispatch table (docs/platform.md), and a loader library is not a dependency.
#include <GL/glcorearb.h>

#include <string>

// Tokens glcorearb.h lacks (EXT_texture_sRGB + EXT_texture_compression_s3tc, which llvmpipe has).
#ifndef GL_COMPRESSED_SRGB_ALPHA_S3TC_DXT1_EXT
#define GL_COMPRESSED_SRGB_ALPHA_S3TC_DXT1_EXT 0x8C4D
#endif
#ifndef GL_COMPRESSED_SRGB_ALPHA_S3TC_DXT5_EXT
#define GL_COMPRESSED_SRGB_ALPHA_S3TC_DXT5_EXT 0x8C4F
#endif

namespace lightshop::runtime {

// X(type, name): every entry point the runtime uses, so adding one is one line.
#define LIGHTSHOP_GL_FUNCTIONS(X)                              \
  X(PFNGLGETSTRINGPROC, GetString)                             \
  X(PFNGLGETINTEGERVPROC, GetIntegerv)                         \
  X(PFNGLGETERRORPROC, GetError)                               \
  X(PFNGLGENTEXTURESPROC, GenTextures)                         \
  X(PFNGLDELETETEXTURESPROC, DeleteTextures)                   \
  X(PFNGLBINDTEXTUREPROC, BindTexture)                         \
  X(PFNGLACTIVETEXTUREPROC, ActiveTexture)                     \
  X(PFNGLTEXPARAMETERIPROC, TexParameteri)                     \
  X(PFNGLTEXPARAMETERFVPROC, TexParameterfv)                   \
  X(PFNGLTEXSTORAGE2DPROC, TexStorage2D)                       \
  X(PFNGLTEXSTORAGE3DPROC, TexStorage3D)                       \
  X(PFNGLTEXSUBIMAGE2DPROC, TexSubImage2D)                     \
  X(PFNGLTEXSUBIMAGE3DPROC, TexSubImage3D)                     \
  X(PFNGLCOMPRESSEDTEXSUBIMAGE3DPROC, CompressedTexSubImage3D) \
  X(PFNGLPIXELSTOREIPROC, PixelStorei)                         \
  X(PFNGLGENFRAMEBUFFERSPROC, GenFramebuffers)                 \
  X(PFNGLDELETEFRAMEBUFFERSPROC, DeleteFramebuffers)           \
  X(PFNGLBINDFRAMEBUFFERPROC, BindFramebuffer)                 \
  X(PFNGLFRAMEBUFFERTEXTURE2DPROC, FramebufferTexture2D)       \
  X(PFNGLCHECKFRAMEBUFFERSTATUSPROC, CheckFramebufferStatus)   \
  X(PFNGLBLITFRAMEBUFFERPROC, BlitFramebuffer)                 \
  X(PFNGLVIEWPORTPROC, Viewport)                               \
  X(PFNGLCLEARCOLORPROC, ClearColor)                           \
  X(PFNGLCLEARPROC, Clear)                                     \
  X(PFNGLCOLORMASKPROC, ColorMask)                             \
  X(PFNGLENABLEPROC, Enable)                                   \
  X(PFNGLDISABLEPROC, Disable)                                 \
  X(PFNGLCREATESHADERPROC, CreateShader)                       \
  X(PFNGLSHADERSOURCEPROC, ShaderSource)                       \
  X(PFNGLCOMPILESHADERPROC, CompileShader)                     \
  X(PFNGLGETSHADERIVPROC, GetShaderiv)                         \
  X(PFNGLGETSHADERINFOLOGPROC, GetShaderInfoLog)               \
  X(PFNGLDELETESHADERPROC, DeleteShader)                       \
  X(PFNGLCREATEPROGRAMPROC, CreateProgram)                     \
  X(PFNGLATTACHSHADERPROC, AttachShader)                       \
  X(PFNGLLINKPROGRAMPROC, LinkProgram)                         \
  X(PFNGLGETPROGRAMIVPROC, GetProgramiv)                       \
  X(PFNGLGETPROGRAMINFOLOGPROC, GetProgramInfoLog)             \
  X(PFNGLUSEPROGRAMPROC, UseProgram)                           \
  X(PFNGLDELETEPROGRAMPROC, DeleteProgram)                     \
  X(PFNGLGETUNIFORMLOCATIONPROC, GetUniformLocation)           \
  X(PFNGLUNIFORM1IPROC, Uniform1i)                             \
  X(PFNGLUNIFORM1IVPROC, Uniform1iv)                           \
  X(PFNGLUNIFORM2IVPROC, Uniform2iv)                           \
  X(PFNGLUNIFORM3IVPROC, Uniform3iv)                           \
  X(PFNGLUNIFORM4IVPROC, Uniform4iv)                           \
  X(PFNGLUNIFORM1UIVPROC, Uniform1uiv)                         \
  X(PFNGLUNIFORM1FVPROC, Uniform1fv)                           \
  X(PFNGLUNIFORM2FVPROC, Uniform2fv)                           \
  X(PFNGLUNIFORM3FVPROC, Uniform3fv)                           \
  X(PFNGLUNIFORM4FVPROC, Uniform4fv)                           \
  X(PFNGLUNIFORMMATRIX2FVPROC, UniformMatrix2fv)               \
  X(PFNGLUNIFORMMATRIX3FVPROC, UniformMatrix3fv)               \
  X(PFNGLUNIFORMMATRIX4FVPROC, UniformMatrix4fv)               \
  X(PFNGLGENVERTEXARRAYSPROC, GenVertexArrays)                 \
  X(PFNGLDELETEVERTEXARRAYSPROC, DeleteVertexArrays)           \
  X(PFNGLBINDVERTEXARRAYPROC, BindVertexArray)                 \
  X(PFNGLDRAWARRAYSPROC, DrawArrays)                           \
  X(PFNGLREADPIXELSPROC, ReadPixels)                           \
  X(PFNGLREADBUFFERPROC, ReadBuffer)                           \
  X(PFNGLDRAWBUFFERSPROC, DrawBuffers)                         \
  X(PFNGLFINISHPROC, Finish)                                   \
  X(PFNGLSCISSORPROC, Scissor)                                 \
  X(PFNGLISENABLEDPROC, IsEnabled)

// Entry points some contexts lack (OpenGL 4.3's storage buffers, for a host engine's framebuffer:
// docs/glsl-interface.md, "Loop status"): loaded when present, null otherwise.
#define LIGHTSHOP_GL_OPTIONAL_FUNCTIONS(X)       \
  X(PFNGLGENBUFFERSPROC, GenBuffers)             \
  X(PFNGLDELETEBUFFERSPROC, DeleteBuffers)       \
  X(PFNGLBINDBUFFERPROC, BindBuffer)             \
  X(PFNGLBINDBUFFERBASEPROC, BindBufferBase)     \
  X(PFNGLBINDBUFFERRANGEPROC, BindBufferRange)   \
  X(PFNGLBUFFERDATAPROC, BufferData)             \
  X(PFNGLGETBUFFERSUBDATAPROC, GetBufferSubData) \
  X(PFNGLMEMORYBARRIERPROC, MemoryBarrier)       \
  X(PFNGLGETINTEGER64I_VPROC, GetInteger64i_v)   \
  X(PFNGLGETINTEGERI_VPROC, GetIntegeri_v)

using GlProc = void (*)();
using GetProcAddress = GlProc (*)(const char* name);

struct Gl {
#define LIGHTSHOP_GL_MEMBER(type, name) type name = nullptr;
  LIGHTSHOP_GL_FUNCTIONS(LIGHTSHOP_GL_MEMBER)
  LIGHTSHOP_GL_OPTIONAL_FUNCTIONS(LIGHTSHOP_GL_MEMBER)
#undef LIGHTSHOP_GL_MEMBER

  // Loads every entry point; returns the name of the first required one missing, or "" on success.
  std::string load(GetProcAddress get);
};

// "GL_INVALID_ENUM" and friends.
const char* gl_error_name(GLenum error);

}  // namespace lightshop::runtime
