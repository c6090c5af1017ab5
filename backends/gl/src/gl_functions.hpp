// The GL 4.5 entry points the backend uses, as a table owned by each device
// and filled through the host's getProcAddress. X(Name, UPPER) expands to a
// member `PFNGL<UPPER>PROC Name` loaded from "gl<Name>".
#pragma once

#include <GL/glcorearb.h>

#include <string>

#include "postfx/error.hpp"
#include "postfx/gl/gl_device.hpp"

namespace postfx::gl {

#define POSTFX_GL_FUNCTIONS(X)                                               \
  /* queries and fixed-function state */                                   \
  X(GetString, GETSTRING)                                                  \
  X(GetError, GETERROR)                                                    \
  X(GetStringi, GETSTRINGI)                                                \
  X(GetIntegerv, GETINTEGERV)                                              \
  X(GetIntegeri_v, GETINTEGERI_V)                                          \
  X(GetInteger64i_v, GETINTEGER64I_V)                                      \
  X(GetFloati_v, GETFLOATI_V)                                              \
  X(GetBooleani_v, GETBOOLEANI_V)                                          \
  X(GetPointerv, GETPOINTERV)                                              \
  X(IsEnabled, ISENABLED)                                                  \
  X(IsEnabledi, ISENABLEDI)                                                \
  X(Enable, ENABLE)                                                        \
  X(Disable, DISABLE)                                                      \
  X(Enablei, ENABLEI)                                                      \
  X(Disablei, DISABLEI)                                                    \
  X(ColorMaski, COLORMASKI)                                                \
  X(PolygonMode, POLYGONMODE)                                              \
  X(ClipControl, CLIPCONTROL)                                              \
  X(ViewportIndexedf, VIEWPORTINDEXEDF)                                    \
  X(PixelStorei, PIXELSTOREI)                                              \
  X(Flush, FLUSH)                                                          \
  /* textures and samplers */                                              \
  X(CreateTextures, CREATETEXTURES)                                        \
  X(DeleteTextures, DELETETEXTURES)                                        \
  X(IsTexture, ISTEXTURE)                                                  \
  X(TextureStorage2D, TEXTURESTORAGE2D)                                    \
  X(TextureSubImage2D, TEXTURESUBIMAGE2D)                                  \
  X(ClearTexImage, CLEARTEXIMAGE)                                          \
  X(GetTextureImage, GETTEXTUREIMAGE)                                      \
  X(GetTextureParameteriv, GETTEXTUREPARAMETERIV)                          \
  X(GetTextureLevelParameteriv, GETTEXTURELEVELPARAMETERIV)                \
  X(ActiveTexture, ACTIVETEXTURE)                                          \
  X(BindTexture, BINDTEXTURE)                                              \
  X(CreateSamplers, CREATESAMPLERS)                                        \
  X(DeleteSamplers, DELETESAMPLERS)                                        \
  X(SamplerParameteri, SAMPLERPARAMETERI)                                  \
  X(BindSampler, BINDSAMPLER)                                              \
  /* framebuffers, buffers, vertex arrays */                               \
  X(CreateFramebuffers, CREATEFRAMEBUFFERS)                                \
  X(DeleteFramebuffers, DELETEFRAMEBUFFERS)                                \
  X(NamedFramebufferTexture, NAMEDFRAMEBUFFERTEXTURE)                      \
  X(NamedFramebufferDrawBuffer, NAMEDFRAMEBUFFERDRAWBUFFER)                \
  X(CheckNamedFramebufferStatus, CHECKNAMEDFRAMEBUFFERSTATUS)              \
  X(BindFramebuffer, BINDFRAMEBUFFER)                                      \
  X(CreateBuffers, CREATEBUFFERS)                                          \
  X(DeleteBuffers, DELETEBUFFERS)                                          \
  X(NamedBufferStorage, NAMEDBUFFERSTORAGE)                                \
  X(NamedBufferSubData, NAMEDBUFFERSUBDATA)                                \
  X(GetNamedBufferParameteriv, GETNAMEDBUFFERPARAMETERIV)                  \
  X(BindBuffer, BINDBUFFER)                                                \
  X(BindBufferBase, BINDBUFFERBASE)                                        \
  X(BindBufferRange, BINDBUFFERRANGE)                                      \
  X(CreateVertexArrays, CREATEVERTEXARRAYS)                                \
  X(DeleteVertexArrays, DELETEVERTEXARRAYS)                                \
  X(BindVertexArray, BINDVERTEXARRAY)                                      \
  X(DrawArrays, DRAWARRAYS)                                                \
  /* shaders and programs */                                               \
  X(CreateShader, CREATESHADER)                                            \
  X(DeleteShader, DELETESHADER)                                            \
  X(ShaderSource, SHADERSOURCE)                                            \
  X(CompileShader, COMPILESHADER)                                          \
  X(ShaderBinary, SHADERBINARY)                                            \
  X(GetShaderiv, GETSHADERIV)                                              \
  X(GetShaderInfoLog, GETSHADERINFOLOG)                                    \
  X(CreateProgram, CREATEPROGRAM)                                          \
  X(DeleteProgram, DELETEPROGRAM)                                          \
  X(AttachShader, ATTACHSHADER)                                            \
  X(DetachShader, DETACHSHADER)                                            \
  X(LinkProgram, LINKPROGRAM)                                              \
  X(GetProgramiv, GETPROGRAMIV)                                            \
  X(GetProgramInfoLog, GETPROGRAMINFOLOG)                                  \
  X(UseProgram, USEPROGRAM)                                                \
  /* KHR_debug (core since 4.3) */                                         \
  X(DebugMessageCallback, DEBUGMESSAGECALLBACK)                            \
  X(ObjectLabel, OBJECTLABEL)

struct GlFunctions {
#define POSTFX_GL_DECLARE(name, upper) PFNGL##upper##PROC name = nullptr;
  POSTFX_GL_FUNCTIONS(POSTFX_GL_DECLARE)
#undef POSTFX_GL_DECLARE
  // GL_ARB_gl_spirv: glSpecializeShader (core 4.6) or glSpecializeShaderARB;
  // null when the extension is not advertised.
  PFNGLSPECIALIZESHADERPROC SpecializeShader = nullptr;
};

// Checks the current context (GL >= 4.5, core profile) and fills every entry
// of the table; the Error names the first thing missing.
Status loadGlFunctions(GetProcAddress getProcAddress, GlFunctions& out);

// Whether `name` is in the context's extension list.
bool hasExtension(const GlFunctions& gl, const char* name);

// A GL info log (shader or program) as one line: trailing whitespace removed,
// newlines turned into "; ".
std::string oneLine(std::string log);

}  // namespace postfx::gl
