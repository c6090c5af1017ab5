#include "render/gl/gl_scene_assets.hpp"

#include <cstddef>
#include <string>

#include "render/cel_lookup.hpp"

namespace postfx::demo::glhost {
namespace {

Error sceneError(const std::string& what) {
  return makeError(ErrorCode::InvalidArgument, "gl demo backend: setScene: " + what);
}

Status checkImageRef(int image, size_t imageCount, size_t material, const char* which) {
  if (image < -1 || (image >= 0 && static_cast<size_t>(image) >= imageCount)) {
    return sceneError("material " + std::to_string(material) + ": " + which + " " + std::to_string(image) +
                      " is not an image (the scene has " + std::to_string(imageCount) + ")");
  }
  return okStatus();
}

GLuint createSampler(const HostFunctions& gl, GLint filter, GLint wrap) {
  GLuint s = 0;
  gl.CreateSamplers(1, &s);
  gl.SamplerParameteri(s, GL_TEXTURE_MIN_FILTER, filter);  // no mipmaps
  gl.SamplerParameteri(s, GL_TEXTURE_MAG_FILTER, filter);
  gl.SamplerParameteri(s, GL_TEXTURE_WRAP_S, wrap);
  gl.SamplerParameteri(s, GL_TEXTURE_WRAP_T, wrap);
  gl.SamplerParameteri(s, GL_TEXTURE_WRAP_R, wrap);
  return s;
}

GLuint createRgba8(const HostFunctions& gl, GLenum internalFormat, uint32_t w, uint32_t h, const uint8_t* pixels) {
  GLuint t = 0;
  gl.CreateTextures(GL_TEXTURE_2D, 1, &t);
  gl.TextureStorage2D(t, 1, internalFormat, static_cast<GLsizei>(w), static_cast<GLsizei>(h));
  // RGBA8 rows are multiples of 4 bytes: the default unpack alignment fits.
  gl.TextureSubImage2D(t, 0, 0, 0, static_cast<GLsizei>(w), static_cast<GLsizei>(h), GL_RGBA, GL_UNSIGNED_BYTE,
                       pixels);
  return t;
}

void setupVertexArray(const HostFunctions& gl, MeshBuffers& m) {
  gl.CreateVertexArrays(1, &m.vao);
  gl.VertexArrayVertexBuffer(m.vao, 0, m.vertices, 0, sizeof(SceneVertex));
  gl.VertexArrayElementBuffer(m.vao, m.indices);
  struct Attribute {
    GLint components;
    size_t offset;
  };
  const Attribute attributes[4] = {{3, offsetof(SceneVertex, position)},
                                   {3, offsetof(SceneVertex, prevPosition)},
                                   {3, offsetof(SceneVertex, normal)},
                                   {2, offsetof(SceneVertex, uv)}};
  for (GLuint location = 0; location < 4; ++location) {
    gl.EnableVertexArrayAttrib(m.vao, location);
    gl.VertexArrayAttribFormat(m.vao, location, attributes[location].components, GL_FLOAT, GL_FALSE,
                               static_cast<GLuint>(attributes[location].offset));
    gl.VertexArrayAttribBinding(m.vao, location, 0);
  }
}

}  // namespace

Status validateScene(const RenderScene& scene) {
  if (scene.materials.empty()) return sceneError("the scene has no material (at least the default one is needed)");
  for (size_t i = 0; i < scene.images.size(); ++i) {
    const RenderImage& img = scene.images[i];
    if (img.width == 0 || img.height == 0 || img.pixels.size() != size_t(img.width) * img.height * 4) {
      return sceneError("image " + std::to_string(i) + " is " + std::to_string(img.width) + "x" +
                        std::to_string(img.height) + " with " + std::to_string(img.pixels.size()) +
                        " bytes (needs >= 1x1 and width*height*4 bytes)");
    }
  }
  for (size_t i = 0; i < scene.materials.size(); ++i) {
    POSTFX_TRY(checkImageRef(scene.materials[i].baseTexture, scene.images.size(), i, "baseTexture"));
    POSTFX_TRY(checkImageRef(scene.materials[i].emissiveTexture, scene.images.size(), i, "emissiveTexture"));
  }
  for (size_t m = 0; m < scene.meshes.size(); ++m) {
    const RenderMesh& mesh = scene.meshes[m];
    const std::string where = "mesh " + std::to_string(m);
    if (mesh.vertices.empty() || mesh.indices.empty() || mesh.indices.size() % 3 != 0) {
      return sceneError(where + " has " + std::to_string(mesh.vertices.size()) + " vertices and " +
                        std::to_string(mesh.indices.size()) +
                        " indices (needs vertices and a non-empty triangle list)");
    }
    if (mesh.material >= scene.materials.size()) {
      return sceneError(where + ": material " + std::to_string(mesh.material) + " does not exist (the scene has " +
                        std::to_string(scene.materials.size()) + ")");
    }
    for (size_t k = 0; k < mesh.indices.size(); ++k) {
      if (mesh.indices[k] >= mesh.vertices.size()) {
        return sceneError(where + ": index " + std::to_string(k) + " is " + std::to_string(mesh.indices[k]) +
                          ", the mesh has " + std::to_string(mesh.vertices.size()) + " vertices");
      }
    }
  }
  return okStatus();
}

SceneAssets::~SceneAssets() {
  releaseScene();
  if (white_ != 0) gl_.DeleteTextures(1, &white_);
  if (cel_ != 0) gl_.DeleteTextures(1, &cel_);
  if (materialSampler_ != 0) gl_.DeleteSamplers(1, &materialSampler_);
  if (celSampler_ != 0) gl_.DeleteSamplers(1, &celSampler_);
}

Status SceneAssets::createShared() {
  const uint8_t white[4] = {255, 255, 255, 255};
  white_ = createRgba8(gl_, GL_SRGB8_ALPHA8, 1, 1, white);
  const ShadingParams defaults;
  celSteps_ = defaults.celSteps;
  const std::vector<uint8_t> lookup = demo::celLookup(celSteps_);
  cel_ = createRgba8(gl_, GL_RGBA8, kCelLookupWidth, 1, lookup.data());
  materialSampler_ = createSampler(gl_, GL_LINEAR, GL_REPEAT);
  celSampler_ = createSampler(gl_, GL_NEAREST, GL_CLAMP_TO_EDGE);
  if (white_ == 0 || cel_ == 0 || materialSampler_ == 0 || celSampler_ == 0) {
    return makeError(ErrorCode::BackendError, "gl demo backend: glCreateTextures/glCreateSamplers returned 0");
  }
  return okStatus();
}

Status SceneAssets::upload(const RenderScene& scene) {
  POSTFX_TRY(validateScene(scene));
  releaseScene();
  for (const RenderImage& img : scene.images) {
    images_.push_back(createRgba8(gl_, GL_SRGB8_ALPHA8, img.width, img.height, img.pixels.data()));
  }
  materials_ = scene.materials;
  for (const RenderMesh& mesh : scene.meshes) {
    MeshBuffers m;
    m.vertexCount = static_cast<uint32_t>(mesh.vertices.size());
    m.indexCount = static_cast<GLsizei>(mesh.indices.size());
    m.material = mesh.material;
    m.dynamic = mesh.dynamic;
    gl_.CreateBuffers(1, &m.vertices);
    gl_.NamedBufferStorage(m.vertices, static_cast<GLsizeiptr>(mesh.vertices.size() * sizeof(SceneVertex)),
                           mesh.vertices.data(), mesh.dynamic ? GL_DYNAMIC_STORAGE_BIT : 0);
    gl_.CreateBuffers(1, &m.indices);
    gl_.NamedBufferStorage(m.indices, static_cast<GLsizeiptr>(mesh.indices.size() * sizeof(uint32_t)),
                           mesh.indices.data(), 0);
    setupVertexArray(gl_, m);
    meshes_.push_back(m);
  }
  loaded_ = true;
  return okStatus();
}

Status SceneAssets::updateDynamic(const std::vector<std::vector<SceneVertex>>& dynamicVertices) {
  bool anyDynamic = false;
  for (const MeshBuffers& m : meshes_) anyDynamic = anyDynamic || m.dynamic;
  if (dynamicVertices.empty() && !anyDynamic) return okStatus();
  if (dynamicVertices.size() != meshes_.size()) {
    return makeError(ErrorCode::InvalidArgument,
                     "gl demo backend: frame: dynamicVertices has " + std::to_string(dynamicVertices.size()) +
                         " entries, the scene has " + std::to_string(meshes_.size()) + " meshes");
  }
  for (size_t i = 0; i < meshes_.size(); ++i) {
    const MeshBuffers& m = meshes_[i];
    if (!m.dynamic) continue;
    const auto& v = dynamicVertices[i];
    if (v.size() != m.vertexCount) {
      return makeError(ErrorCode::InvalidArgument,
                       "gl demo backend: frame: dynamic mesh " + std::to_string(i) + " got " +
                           std::to_string(v.size()) + " vertices, it has " + std::to_string(m.vertexCount));
    }
    gl_.NamedBufferSubData(m.vertices, 0, static_cast<GLsizeiptr>(v.size() * sizeof(SceneVertex)), v.data());
  }
  return okStatus();
}

void SceneAssets::setCelSteps(uint32_t steps) {
  if (steps == celSteps_) return;
  celSteps_ = steps;
  const std::vector<uint8_t> lookup = demo::celLookup(steps);  // only when the steps change
  gl_.TextureSubImage2D(cel_, 0, 0, 0, static_cast<GLsizei>(kCelLookupWidth), 1, GL_RGBA, GL_UNSIGNED_BYTE,
                        lookup.data());
}

void SceneAssets::releaseScene() {
  for (MeshBuffers& m : meshes_) {
    if (m.vao != 0) gl_.DeleteVertexArrays(1, &m.vao);
    if (m.vertices != 0) gl_.DeleteBuffers(1, &m.vertices);
    if (m.indices != 0) gl_.DeleteBuffers(1, &m.indices);
  }
  meshes_.clear();
  for (GLuint t : images_) gl_.DeleteTextures(1, &t);
  images_.clear();
  materials_.clear();
  loaded_ = false;
}

}  // namespace postfx::demo::glhost
