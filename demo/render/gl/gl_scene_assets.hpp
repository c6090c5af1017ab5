// What setScene() uploads and the scene pass samples: per mesh a vertex
// buffer, an index buffer and a vertex array (one binding of SceneVertex,
// 44 bytes; attributes 0..3 = float3 position, float3 prevPosition, float3
// normal, float2 uv); per image a GL_SRGB8_ALPHA8 texture (one level); the
// 1x1 white texture standing in for a material without one; the cel lookup
// (render/cel_lookup.hpp, GL_RGBA8 kCelLookupWidth x 1); and the two sampler
// objects: materials linear + REPEAT (no mips), the cel lookup nearest + clamp.
//
// Static meshes are uploaded once (immutable storage); dynamic ones get
// GL_DYNAMIC_STORAGE_BIT and are rewritten each frame by updateDynamic()
// (glNamedBufferSubData). Nothing here creates GL objects after setScene().
#pragma once

#include <cstdint>
#include <vector>

#include "postfx/error.hpp"
#include "render/gl/gl_host_functions.hpp"
#include "render/render_types.hpp"

namespace postfx::demo::glhost {

struct MeshBuffers {
  GLuint vertices = 0, indices = 0, vao = 0;
  GLsizei indexCount = 0;
  uint32_t vertexCount = 0;
  uint32_t material = 0;
  bool dynamic = false;
};

class SceneAssets {
 public:
  explicit SceneAssets(const HostFunctions& gl) : gl_(gl) {}
  ~SceneAssets();
  SceneAssets(const SceneAssets&) = delete;
  SceneAssets& operator=(const SceneAssets&) = delete;

  // The white texture, cel lookup and samplers (once, before any scene).
  Status createShared();
  // Validates `scene` (indices, material and image references, image sizes)
  // and replaces the previous one; on error the previous scene is kept.
  Status upload(const RenderScene& scene);
  // This frame's vertices for dynamic meshes (FrameDesc::dynamicVertices).
  Status updateDynamic(const std::vector<std::vector<SceneVertex>>& dynamicVertices);
  // Rewrites the cel lookup when `steps` differs from the current one.
  void setCelSteps(uint32_t steps);

  const std::vector<MeshBuffers>& meshes() const { return meshes_; }
  const std::vector<RenderMaterial>& materials() const { return materials_; }
  // The texture to sample for an image index (-1: the white texture).
  GLuint imageTexture(int image) const { return image < 0 ? white_ : images_[static_cast<size_t>(image)]; }
  GLuint celLookup() const { return cel_; }
  GLuint materialSampler() const { return materialSampler_; }
  GLuint celSampler() const { return celSampler_; }
  bool hasScene() const { return loaded_; }

 private:
  void releaseScene();

  const HostFunctions& gl_;
  std::vector<MeshBuffers> meshes_;
  std::vector<RenderMaterial> materials_;
  std::vector<GLuint> images_;
  GLuint white_ = 0, cel_ = 0, materialSampler_ = 0, celSampler_ = 0;
  uint32_t celSteps_ = 0;
  bool loaded_ = false;
};

// "mesh 3: index 7 is 120, the mesh has 100 vertices"-style validation of a
// scene before anything is uploaded.
Status validateScene(const RenderScene& scene);

}  // namespace postfx::demo::glhost
