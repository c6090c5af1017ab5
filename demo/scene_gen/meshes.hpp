// Procedural geometry for the bundled scene: indexed triangle lists with
// normals and UVs, counter-clockwise front faces (glTF's convention: every
// triangle's geometric normal agrees with its vertices' normals). Degenerate
// triangles (at sphere poles) are left out.
#pragma once

#include <glm/glm.hpp>

#include <cstdint>
#include <vector>

namespace postfx::demo::scene_gen {

struct MorphTargetData {
  std::vector<glm::vec3> positions;  // displacements, one per vertex
  std::vector<glm::vec3> normals;    // displacements, one per vertex
};

struct MeshData {
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;
  std::vector<glm::vec2> uv0;
  std::vector<uint32_t> indices;       // triangle list
  std::vector<glm::u16vec4> joints;    // skinned meshes only
  std::vector<glm::vec4> weights;      // skinned meshes only, each sums to 1
  std::vector<MorphTargetData> targets;

  size_t vertexCount() const { return positions.size(); }
  size_t triangleCount() const { return indices.size() / 3; }
};

// A square in the y = 0 plane centred on the origin, normal +Y, UVs running
// 0..uvRepeat across it (for a repeating texture).
MeshData makePlane(float size, uint32_t subdivisions, float uvRepeat);
// An axis-aligned box of the given edge lengths centred on `center`.
MeshData makeBox(glm::vec3 size, glm::vec3 center = glm::vec3(0.0f));
// A UV sphere centred on the origin: `sectors` around Y, `stacks` pole to pole.
MeshData makeSphere(float radius, uint32_t sectors, uint32_t stacks);
// A cylinder along +Y from y = 0 to y = height, `rings` segments high, with
// flat caps.
MeshData makeCylinder(float radius, float height, uint32_t sides, uint32_t rings);
// A cone along +Y, base disc at y = 0 (radius), apex at y = height.
MeshData makeCone(float radius, float height, uint32_t sides);

// Appends `src` transformed by `transform` (normals by its inverse
// transpose) to `dst`. Neither may carry skin or morph data.
void appendTransformed(MeshData& dst, const MeshData& src, const glm::mat4& transform);

// Skins a column along +Y to a chain of `jointCount` joints, joint j at
// y = j * boneLength: each vertex gets smooth weights over all joints (a
// Gaussian of its distance to each bone's middle, normalised), written into
// the 4 JOINTS_0/WEIGHTS_0 slots (unused slots: joint 0, weight 0). Weights
// sum to 1 to float precision.
void skinColumn(MeshData& mesh, uint32_t jointCount, float boneLength);

// Adds two morph targets to a sphere centred on the origin: target 0 scales
// y by (1 + stretchY), target 1 scales x and z by (1 + bulgeXZ). Normal
// displacements are the exact ellipsoid normal minus the sphere's.
void addStretchTargets(MeshData& sphere, float stretchY, float bulgeXZ);

}  // namespace postfx::demo::scene_gen
