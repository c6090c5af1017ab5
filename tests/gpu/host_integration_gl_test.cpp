// Host integration, GL: postfx on the host's context and textures, and the GL
// state postfx promises to restore.
#include <GL/glcorearb.h>
#include <gtest/gtest.h>

#include <cstring>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

#include "postfx/chain.hpp"
#include "postfx/gl/gl_device.hpp"
#include "postfx/support/osmesa_context.hpp"
#include "postfx/support/test_images.hpp"
#include "support/compare.hpp"
#include "support/gpu_fixture.hpp"
#include "gpu/host_integration_common.hpp"


namespace postfx::testing {
namespace {

using namespace host;

// -------------------------------------------------------------------- GL host

// The few GL entry points the host uses, fetched like a host's loader would.
struct HostGl {
  PFNGLGENTEXTURESPROC GenTextures = nullptr;
  PFNGLDELETETEXTURESPROC DeleteTextures = nullptr;
  PFNGLBINDTEXTUREPROC BindTexture = nullptr;
  PFNGLISTEXTUREPROC IsTexture = nullptr;
  PFNGLTEXSTORAGE2DPROC TexStorage2D = nullptr;
  PFNGLTEXSUBIMAGE2DPROC TexSubImage2D = nullptr;
  PFNGLTEXPARAMETERIPROC TexParameteri = nullptr;
  PFNGLPIXELSTOREIPROC PixelStorei = nullptr;
  PFNGLGETINTEGERVPROC GetIntegerv = nullptr;
  PFNGLGETINTEGERI_VPROC GetIntegeri_v = nullptr;
  PFNGLISENABLEDPROC IsEnabled = nullptr;
  PFNGLENABLEPROC Enable = nullptr;
  PFNGLDISABLEPROC Disable = nullptr;
  PFNGLVIEWPORTPROC Viewport = nullptr;
  PFNGLACTIVETEXTUREPROC ActiveTexture = nullptr;
  PFNGLUSEPROGRAMPROC UseProgram = nullptr;
  PFNGLGETERRORPROC GetError = nullptr;
  PFNGLFINISHPROC Finish = nullptr;
  PFNGLGETTEXTUREIMAGEPROC GetTextureImage = nullptr;

  // Empty on success, else the first missing name.
  std::string load(gl::GetProcAddress get) {
    std::string missing;
    auto fetch = [&](auto& fn, const char* name) {
      fn = reinterpret_cast<std::remove_reference_t<decltype(fn)>>(get(name));
      if (!fn && missing.empty()) missing = name;
    };
    fetch(GenTextures, "glGenTextures");
    fetch(DeleteTextures, "glDeleteTextures");
    fetch(BindTexture, "glBindTexture");
    fetch(IsTexture, "glIsTexture");
    fetch(TexStorage2D, "glTexStorage2D");
    fetch(TexSubImage2D, "glTexSubImage2D");
    fetch(TexParameteri, "glTexParameteri");
    fetch(PixelStorei, "glPixelStorei");
    fetch(GetIntegerv, "glGetIntegerv");
    fetch(GetIntegeri_v, "glGetIntegeri_v");
    fetch(IsEnabled, "glIsEnabled");
    fetch(Enable, "glEnable");
    fetch(Disable, "glDisable");
    fetch(Viewport, "glViewport");
    fetch(ActiveTexture, "glActiveTexture");
    fetch(UseProgram, "glUseProgram");
    fetch(GetError, "glGetError");
    fetch(Finish, "glFinish");
    fetch(GetTextureImage, "glGetTextureImage");
    return missing;
  }
  GLint integer(GLenum what) const {
    GLint v = -1;
    GetIntegerv(what, &v);
    return v;
  }
  // The texture bound to GL_TEXTURE_2D on `unit`; leaves GL_TEXTURE0 + `restoreUnit` active.
  GLint binding2D(GLenum unit, GLenum restoreUnit) const {
    ActiveTexture(unit);
    const GLint v = integer(GL_TEXTURE_BINDING_2D);
    ActiveTexture(restoreUnit);
    return v;
  }
};

TEST(HostIntegration, glspirv_hostContextAndImportedTexture) {
  auto context = support::OsmesaContext::create();
  ASSERT_TRUE(context.ok()) << context.error().describe();
  HostGl glh;
  const std::string missing = glh.load(support::OsmesaContext::procAddress());
  ASSERT_TRUE(missing.empty()) << "missing GL function " << missing;

  const Image input = encode(support::photoLike(kWidth, kHeight), Format::RGBA8_UNORM);

  // The host's textures: the one postfx imports (bound on unit 0, which
  // postfx never touches) and a marker bound on unit 1, which postfx uses.
  GLuint names[2] = {0, 0};
  glh.GenTextures(2, names);
  const GLuint hostTexture = names[0], marker = names[1];
  glh.ActiveTexture(GL_TEXTURE0);
  glh.BindTexture(GL_TEXTURE_2D, hostTexture);
  glh.TexStorage2D(GL_TEXTURE_2D, 1, GL_RGBA8, kWidth, kHeight);
  glh.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glh.TexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, kWidth, kHeight, GL_RGBA, GL_UNSIGNED_BYTE, input.bytes.data());
  glh.PixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glh.ActiveTexture(GL_TEXTURE1);
  glh.BindTexture(GL_TEXTURE_2D, marker);
  glh.TexStorage2D(GL_TEXTURE_2D, 1, GL_RGBA8, 4, 4);
  ASSERT_EQ(glh.GetError(), static_cast<GLenum>(GL_NO_ERROR)) << "host texture setup";

  // The host's state postfx must leave as it found it.
  glh.Viewport(3, 5, 17, 11);
  glh.Enable(GL_BLEND);
  glh.UseProgram(0);
  glh.ActiveTexture(GL_TEXTURE3);
  struct Snapshot {
    GLint viewport[4], activeTexture, program, unit0, unit1, drawFramebuffer, readFramebuffer, unpackAlignment;
    GLboolean blend, scissor, depth, cull, framebufferSrgb;
  };
  auto snapshot = [&] {
    Snapshot s{};
    glh.GetIntegerv(GL_VIEWPORT, s.viewport);
    s.activeTexture = glh.integer(GL_ACTIVE_TEXTURE);
    s.program = glh.integer(GL_CURRENT_PROGRAM);
    s.unit0 = glh.binding2D(GL_TEXTURE0, static_cast<GLenum>(s.activeTexture));
    s.unit1 = glh.binding2D(GL_TEXTURE1, static_cast<GLenum>(s.activeTexture));
    s.drawFramebuffer = glh.integer(GL_DRAW_FRAMEBUFFER_BINDING);
    s.readFramebuffer = glh.integer(GL_READ_FRAMEBUFFER_BINDING);
    s.unpackAlignment = glh.integer(GL_UNPACK_ALIGNMENT);
    s.blend = glh.IsEnabled(GL_BLEND);
    s.scissor = glh.IsEnabled(GL_SCISSOR_TEST);
    s.depth = glh.IsEnabled(GL_DEPTH_TEST);
    s.cull = glh.IsEnabled(GL_CULL_FACE);
    s.framebufferSrgb = glh.IsEnabled(GL_FRAMEBUFFER_SRGB);
    return s;
  };
  const Snapshot before = snapshot();
  ASSERT_EQ(before.viewport[0], 3);
  ASSERT_EQ(before.viewport[2], 17);
  ASSERT_EQ(before.activeTexture, GL_TEXTURE3);
  ASSERT_EQ(before.unit0, static_cast<GLint>(hostTexture));
  ASSERT_EQ(before.unit1, static_cast<GLint>(marker));
  ASSERT_TRUE(before.blend);
  auto expectRestored = [&](const char* after) {
    const Snapshot now = snapshot();
    for (int i = 0; i < 4; ++i) EXPECT_EQ(now.viewport[i], before.viewport[i]) << "viewport[" << i << "] " << after;
    EXPECT_EQ(now.activeTexture, before.activeTexture) << "active texture unit " << after;
    EXPECT_EQ(now.program, before.program) << "current program " << after;
    EXPECT_EQ(now.unit0, before.unit0) << "GL_TEXTURE_2D on unit 0 " << after;
    EXPECT_EQ(now.unit1, before.unit1) << "GL_TEXTURE_2D on unit 1 " << after;
    EXPECT_EQ(now.drawFramebuffer, before.drawFramebuffer) << "draw framebuffer " << after;
    EXPECT_EQ(now.readFramebuffer, before.readFramebuffer) << "read framebuffer " << after;
    EXPECT_EQ(now.unpackAlignment, before.unpackAlignment) << "unpack alignment " << after;
    EXPECT_EQ(now.blend, before.blend) << "GL_BLEND " << after;
    EXPECT_EQ(now.scissor, before.scissor) << "GL_SCISSOR_TEST " << after;
    EXPECT_EQ(now.depth, before.depth) << "GL_DEPTH_TEST " << after;
    EXPECT_EQ(now.cull, before.cull) << "GL_CULL_FACE " << after;
    EXPECT_EQ(now.framebufferSrgb, before.framebufferSrgb) << "GL_FRAMEBUFFER_SRGB " << after;
  };

  Image viaImport, viaOwn;
  {
    gl::DeviceOptions options;
    options.getProcAddress = support::OsmesaContext::procAddress();
    options.shaderPath = gl::ShaderPath::Spirv;
    options.captureDebugOutput = true;
    auto created = gl::createDevice(options);
    ASSERT_TRUE(created.ok()) << created.error().describe();
    gl::GlDevice& device = **created;
    expectRestored("after createDevice");

    auto imported = device.importTexture(hostTexture, {kWidth, kHeight, Format::RGBA8_UNORM});
    ASSERT_TRUE(imported.ok()) << imported.error().describe();
    {
      auto name = device.nativeTexture(*imported);
      ASSERT_TRUE(name.ok()) << name.error().describe();
      EXPECT_EQ(*name, hostTexture) << "an import's native texture is the host's own";
    }
    {
      auto chain = makeChain(device, {"sepia"});
      auto out = chain->apply({*imported});
      ASSERT_TRUE(out.ok()) << out.error().describe();
      expectRestored("after apply");
      viaImport = Image(kWidth, kHeight, Format::RGBA8_UNORM);
      ASSERT_TRUE(device.download(*out, viaImport.bytes).ok());
      expectRestored("after download");
      // The GL texture behind the chain's output, read by the host itself.
      auto native = device.nativeTexture(*out);
      ASSERT_TRUE(native.ok()) << native.error().describe();
      EXPECT_NE(*native, hostTexture) << "the output is the chain's texture, not the input";
      EXPECT_TRUE(glh.IsTexture(*native));
      Image viaHost(kWidth, kHeight, Format::RGBA8_UNORM);
      glh.PixelStorei(GL_PACK_ALIGNMENT, 1);
      glh.GetTextureImage(*native, 0, GL_RGBA, GL_UNSIGNED_BYTE, static_cast<GLsizei>(viaHost.bytes.size()),
                          viaHost.bytes.data());
      glh.PixelStorei(GL_PACK_ALIGNMENT, 4);
      expectIdentical(viaHost, viaImport, "host glGetTextureImage of nativeTexture vs download");
    }
    {
      auto own = device.createTexture({kWidth, kHeight, Format::RGBA8_UNORM});
      ASSERT_TRUE(own.ok()) << own.error().describe();
      ASSERT_TRUE(device.upload(*own, input.bytes).ok());
      expectRestored("after upload");
      auto chain = makeChain(device, {"sepia"});
      viaOwn = applyAndRead(device, *chain, *own);
      device.destroyTexture(*own);
    }
    expectIdentical(viaImport, viaOwn, "imported GL texture vs postfx texture");
    EXPECT_FALSE(viaImport.bytes == input.bytes) << "sepia changed nothing";

    // The imported texture was only read: postfx sees the host's bytes.
    Image stillInput(kWidth, kHeight, Format::RGBA8_UNORM);
    ASSERT_TRUE(device.download(*imported, stillInput.bytes).ok());
    EXPECT_TRUE(stillInput.bytes == input.bytes) << "imported texture modified";

    device.destroyTexture(*imported);
    glh.Finish();
    EXPECT_TRUE(glh.IsTexture(hostTexture)) << "destroyTexture deleted the host's texture";
    {
      auto name = device.nativeTexture(*imported);
      ASSERT_FALSE(name.ok()) << "destroyed handle still has a native texture";
      EXPECT_EQ(name.error().code, ErrorCode::InvalidHandle);
    }
    {
      auto stale = device.describe(*imported);
      ASSERT_FALSE(stale.ok()) << "destroyed handle still described";
      EXPECT_EQ(stale.error().code, ErrorCode::InvalidHandle);
    }
    expectRestored("after destroyTexture");
    for (const auto& m : device.debugMessages()) ADD_FAILURE() << "GL debug message: " << m;
  }  // the postfx device goes first
  expectRestored("after the device is destroyed");
  EXPECT_TRUE(glh.IsTexture(hostTexture)) << "the host's texture outlived the device";
  glh.DeleteTextures(2, names);
  EXPECT_EQ(glh.GetError(), static_cast<GLenum>(GL_NO_ERROR));
}


}  // namespace
}  // namespace postfx::testing
