// The GL 4.5 entry points the demo's GL host uses, as a table the backend
// owns, filled through the context's getProcAddress (OSMesaGetProcAddress or
// glfwGetProcAddress). libGL is not linked and OSMesa's exported gl* symbols
// are never called directly. X(Name, UPPER) expands to a member
// `PFNGL<UPPER>PROC Name` loaded from "gl<Name>".
#pragma once

#include <GL/glcorearb.h>

#include "postfx/error.hpp"
#include "postfx/gl/gl_device.hpp"

namespace postfx::demo::glhost {

#define POSTFX_DEMO_GL_FUNCTIONS(X)                                    \
  /* queries and fixed-function state */                               \
  X(GetString, GETSTRING)                                              \
  X(GetStringi, GETSTRINGI)                                            \
  X(GetIntegerv, GETINTEGERV)                                          \
  X(Enable, ENABLE)                                                    \
  X(Disable, DISABLE)                                                  \
  X(DepthFunc, DEPTHFUNC)                                              \
  X(DepthMask, DEPTHMASK)                                              \
  X(CullFace, CULLFACE)                                                \
  X(FrontFace, FRONTFACE)                                              \
  X(ClipControl, CLIPCONTROL)                                          \
  X(ColorMaski, COLORMASKI)                                            \
  X(PolygonMode, POLYGONMODE)                                          \
  X(Viewport, VIEWPORT)                                                \
  X(PixelStorei, PIXELSTOREI)                                          \
  X(Finish, FINISH)                                                    \
  /* textures and samplers */                                          \
  X(CreateTextures, CREATETEXTURES)                                    \
  X(DeleteTextures, DELETETEXTURES)                                    \
  X(TextureStorage2D, TEXTURESTORAGE2D)                                \
  X(TextureSubImage2D, TEXTURESUBIMAGE2D)                              \
  X(GetTextureImage, GETTEXTUREIMAGE)                                  \
  X(BindTextureUnit, BINDTEXTUREUNIT)                                  \
  X(CreateSamplers, CREATESAMPLERS)                                    \
  X(DeleteSamplers, DELETESAMPLERS)                                    \
  X(SamplerParameteri, SAMPLERPARAMETERI)                              \
  X(BindSampler, BINDSAMPLER)                                          \
  /* framebuffers and renderbuffers */                                 \
  X(CreateFramebuffers, CREATEFRAMEBUFFERS)                            \
  X(DeleteFramebuffers, DELETEFRAMEBUFFERS)                            \
  X(NamedFramebufferTexture, NAMEDFRAMEBUFFERTEXTURE)                  \
  X(NamedFramebufferRenderbuffer, NAMEDFRAMEBUFFERRENDERBUFFER)        \
  X(NamedFramebufferDrawBuffers, NAMEDFRAMEBUFFERDRAWBUFFERS)          \
  X(NamedFramebufferReadBuffer, NAMEDFRAMEBUFFERREADBUFFER)            \
  X(CheckNamedFramebufferStatus, CHECKNAMEDFRAMEBUFFERSTATUS)          \
  X(BindFramebuffer, BINDFRAMEBUFFER)                                  \
  X(ClearNamedFramebufferfv, CLEARNAMEDFRAMEBUFFERFV)                  \
  X(BlitNamedFramebuffer, BLITNAMEDFRAMEBUFFER)                        \
  X(CreateRenderbuffers, CREATERENDERBUFFERS)                          \
  X(DeleteRenderbuffers, DELETERENDERBUFFERS)                          \
  X(NamedRenderbufferStorage, NAMEDRENDERBUFFERSTORAGE)                \
  /* buffers, vertex arrays, draws */                                  \
  X(CreateBuffers, CREATEBUFFERS)                                      \
  X(DeleteBuffers, DELETEBUFFERS)                                      \
  X(NamedBufferStorage, NAMEDBUFFERSTORAGE)                            \
  X(NamedBufferSubData, NAMEDBUFFERSUBDATA)                            \
  X(BindBufferRange, BINDBUFFERRANGE)                                  \
  X(CreateVertexArrays, CREATEVERTEXARRAYS)                            \
  X(DeleteVertexArrays, DELETEVERTEXARRAYS)                            \
  X(VertexArrayVertexBuffer, VERTEXARRAYVERTEXBUFFER)                  \
  X(VertexArrayElementBuffer, VERTEXARRAYELEMENTBUFFER)                \
  X(VertexArrayAttribFormat, VERTEXARRAYATTRIBFORMAT)                  \
  X(VertexArrayAttribBinding, VERTEXARRAYATTRIBBINDING)                \
  X(EnableVertexArrayAttrib, ENABLEVERTEXARRAYATTRIB)                  \
  X(BindVertexArray, BINDVERTEXARRAY)                                  \
  X(DrawElements, DRAWELEMENTS)                                        \
  /* shaders and programs (SPIR-V through GL_ARB_gl_spirv) */          \
  X(CreateShader, CREATESHADER)                                        \
  X(DeleteShader, DELETESHADER)                                        \
  X(ShaderBinary, SHADERBINARY)                                        \
  X(GetShaderiv, GETSHADERIV)                                          \
  X(GetShaderInfoLog, GETSHADERINFOLOG)                                \
  X(CreateProgram, CREATEPROGRAM)                                      \
  X(DeleteProgram, DELETEPROGRAM)                                      \
  X(AttachShader, ATTACHSHADER)                                        \
  X(DetachShader, DETACHSHADER)                                        \
  X(LinkProgram, LINKPROGRAM)                                          \
  X(GetProgramiv, GETPROGRAMIV)                                        \
  X(GetProgramInfoLog, GETPROGRAMINFOLOG)                              \
  X(UseProgram, USEPROGRAM)

struct HostFunctions {
#define POSTFX_DEMO_GL_DECLARE(name, upper) PFNGL##upper##PROC name = nullptr;
  POSTFX_DEMO_GL_FUNCTIONS(POSTFX_DEMO_GL_DECLARE)
#undef POSTFX_DEMO_GL_DECLARE
  // glSpecializeShader (core 4.6) or glSpecializeShaderARB; loaded only when
  // the context advertises GL_ARB_gl_spirv.
  PFNGLSPECIALIZESHADERPROC SpecializeShader = nullptr;
};

// Fills every entry from the context current on this thread. Errors:
// Unsupported naming the missing function, or GL_ARB_gl_spirv when the
// context lacks it (the scene shaders exist only as SPIR-V).
Status loadHostFunctions(postfx::gl::GetProcAddress getProcAddress, HostFunctions& out);

}  // namespace postfx::demo::glhost
