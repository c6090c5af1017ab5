#include "scene_gen/meshes.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace postfx::demo::scene_gen {
namespace {

constexpr double kTwoPi = 6.28318530717958647692;
constexpr double kPi = 3.14159265358979323846;

uint32_t addVertex(MeshData& m, glm::vec3 p, glm::vec3 n, glm::vec2 uv) {
  m.positions.push_back(p);
  m.normals.push_back(glm::normalize(n));
  m.uv0.push_back(uv);
  return uint32_t(m.positions.size() - 1);
}

// Adds triangle (a, b, c), turned so that its geometric normal agrees with
// its vertex normals; a degenerate triangle (a pole) is left out.
void addTriangle(MeshData& m, uint32_t a, uint32_t b, uint32_t c) {
  const glm::vec3 face = glm::cross(m.positions[b] - m.positions[a], m.positions[c] - m.positions[a]);
  if (glm::length(face) < 1e-9f) return;
  const glm::vec3 vertexNormals = m.normals[a] + m.normals[b] + m.normals[c];
  if (glm::dot(face, vertexNormals) < 0.0f) std::swap(b, c);
  m.indices.insert(m.indices.end(), {a, b, c});
}

void addQuad(MeshData& m, uint32_t a, uint32_t b, uint32_t c, uint32_t d) {
  addTriangle(m, a, b, c);
  addTriangle(m, a, c, d);
}

// A disc cap at height y facing `up` (+1 or -1).
void addCap(MeshData& m, float radius, float y, float up, uint32_t sides) {
  const glm::vec3 n(0.0f, up, 0.0f);
  const uint32_t centre = addVertex(m, glm::vec3(0.0f, y, 0.0f), n, glm::vec2(0.5f));
  const uint32_t first = uint32_t(m.positions.size());
  for (uint32_t j = 0; j <= sides; ++j) {
    const double phi = kTwoPi * j / sides;
    const float c = float(std::cos(phi)), s = float(std::sin(phi));
    addVertex(m, glm::vec3(radius * c, y, radius * s), n, glm::vec2(0.5f + 0.5f * c, 0.5f + 0.5f * s));
  }
  for (uint32_t j = 0; j < sides; ++j) addTriangle(m, centre, first + j, first + j + 1);
}

}  // namespace

MeshData makePlane(float size, uint32_t subdivisions, float uvRepeat) {
  MeshData m;
  const uint32_t n = std::max(1u, subdivisions);
  for (uint32_t i = 0; i <= n; ++i) {
    for (uint32_t j = 0; j <= n; ++j) {
      const float fx = float(j) / float(n), fz = float(i) / float(n);
      addVertex(m, glm::vec3((fx - 0.5f) * size, 0.0f, (fz - 0.5f) * size), glm::vec3(0.0f, 1.0f, 0.0f),
                glm::vec2(fx * uvRepeat, fz * uvRepeat));
    }
  }
  for (uint32_t i = 0; i < n; ++i)
    for (uint32_t j = 0; j < n; ++j) {
      const uint32_t a = i * (n + 1) + j;
      addQuad(m, a, a + 1, a + n + 2, a + n + 1);
    }
  return m;
}

MeshData makeBox(glm::vec3 size, glm::vec3 center) {
  MeshData m;
  const glm::vec3 half = size * 0.5f;
  for (int axis = 0; axis < 3; ++axis) {
    for (float sign : {1.0f, -1.0f}) {
      glm::vec3 n(0.0f), u(0.0f), v(0.0f);
      n[axis] = sign;
      u[(axis + 1) % 3] = 1.0f;
      v[(axis + 2) % 3] = 1.0f;
      const glm::vec3 c = center + n * half;
      const glm::vec3 du = u * half, dv = v * half;
      const uint32_t a = addVertex(m, c - du - dv, n, {0.0f, 0.0f});
      const uint32_t b = addVertex(m, c + du - dv, n, {1.0f, 0.0f});
      const uint32_t cc = addVertex(m, c + du + dv, n, {1.0f, 1.0f});
      const uint32_t d = addVertex(m, c - du + dv, n, {0.0f, 1.0f});
      addQuad(m, a, b, cc, d);
    }
  }
  return m;
}

MeshData makeSphere(float radius, uint32_t sectors, uint32_t stacks) {
  MeshData m;
  for (uint32_t i = 0; i <= stacks; ++i) {
    const double theta = kPi * i / stacks;
    for (uint32_t j = 0; j <= sectors; ++j) {
      const double phi = kTwoPi * j / sectors;
      const glm::vec3 n(float(std::sin(theta) * std::cos(phi)), float(std::cos(theta)),
                        float(std::sin(theta) * std::sin(phi)));
      addVertex(m, radius * n, n, glm::vec2(float(j) / float(sectors), float(i) / float(stacks)));
    }
  }
  for (uint32_t i = 0; i < stacks; ++i)
    for (uint32_t j = 0; j < sectors; ++j) {
      const uint32_t a = i * (sectors + 1) + j;
      addQuad(m, a, a + sectors + 1, a + sectors + 2, a + 1);
    }
  return m;
}

MeshData makeCylinder(float radius, float height, uint32_t sides, uint32_t rings) {
  MeshData m;
  for (uint32_t r = 0; r <= rings; ++r) {
    const float y = height * float(r) / float(rings);
    for (uint32_t j = 0; j <= sides; ++j) {
      const double phi = kTwoPi * j / sides;
      const glm::vec3 n(float(std::cos(phi)), 0.0f, float(std::sin(phi)));
      addVertex(m, glm::vec3(radius * n.x, y, radius * n.z), n,
                glm::vec2(float(j) / float(sides), float(r) / float(rings)));
    }
  }
  for (uint32_t r = 0; r < rings; ++r)
    for (uint32_t j = 0; j < sides; ++j) {
      const uint32_t a = r * (sides + 1) + j;
      addQuad(m, a, a + 1, a + sides + 2, a + sides + 1);
    }
  addCap(m, radius, 0.0f, -1.0f, sides);
  addCap(m, radius, height, 1.0f, sides);
  return m;
}

MeshData makeCone(float radius, float height, uint32_t sides) {
  MeshData m;
  for (uint32_t j = 0; j < sides; ++j) {
    const double phi0 = kTwoPi * j / sides, phi1 = kTwoPi * (j + 1) / sides, mid = 0.5 * (phi0 + phi1);
    auto slopeNormal = [&](double phi) {
      return glm::vec3(float(std::cos(phi) * height), radius, float(std::sin(phi) * height));
    };
    auto rim = [&](double phi) {
      return glm::vec3(float(radius * std::cos(phi)), 0.0f, float(radius * std::sin(phi)));
    };
    const uint32_t a = addVertex(m, rim(phi0), slopeNormal(phi0), {float(j) / float(sides), 0.0f});
    const uint32_t b = addVertex(m, rim(phi1), slopeNormal(phi1), {float(j + 1) / float(sides), 0.0f});
    const uint32_t apex = addVertex(m, glm::vec3(0.0f, height, 0.0f), slopeNormal(mid),
                                    {(float(j) + 0.5f) / float(sides), 1.0f});
    addTriangle(m, a, b, apex);
  }
  addCap(m, radius, 0.0f, -1.0f, sides);
  return m;
}

void appendTransformed(MeshData& dst, const MeshData& src, const glm::mat4& transform) {
  if (!src.joints.empty() || !src.targets.empty() || !dst.joints.empty() || !dst.targets.empty())
    throw std::invalid_argument("meshes: appendTransformed takes plain meshes (no skin, no morph targets)");
  const glm::mat3 normalMatrix = glm::transpose(glm::inverse(glm::mat3(transform)));
  const uint32_t base = uint32_t(dst.positions.size());
  for (size_t i = 0; i < src.positions.size(); ++i) {
    dst.positions.push_back(glm::vec3(transform * glm::vec4(src.positions[i], 1.0f)));
    dst.normals.push_back(glm::normalize(normalMatrix * src.normals[i]));
    dst.uv0.push_back(src.uv0[i]);
  }
  for (uint32_t index : src.indices) dst.indices.push_back(base + index);
}

void skinColumn(MeshData& mesh, uint32_t jointCount, float boneLength) {
  if (jointCount == 0 || jointCount > 4)
    throw std::invalid_argument("meshes: skinColumn takes 1 to 4 joints, not " + std::to_string(jointCount));
  const double sigma = 0.5 * boneLength;
  mesh.joints.assign(mesh.positions.size(), glm::u16vec4(0));
  mesh.weights.assign(mesh.positions.size(), glm::vec4(0.0f));
  for (size_t v = 0; v < mesh.positions.size(); ++v) {
    double w[4] = {0, 0, 0, 0}, sum = 0.0;
    for (uint32_t j = 0; j < jointCount; ++j) {
      const double d = (mesh.positions[v].y - (j + 0.5) * boneLength) / sigma;
      w[j] = std::exp(-d * d);
      sum += w[j];
    }
    // Normalise, then give the largest weight whatever makes the float sum 1.
    uint32_t largest = 0;
    float others = 0.0f;
    for (uint32_t j = 0; j < jointCount; ++j) {
      mesh.joints[v][int(j)] = uint16_t(j);
      mesh.weights[v][int(j)] = float(w[j] / sum);
      if (w[j] > w[largest]) largest = j;
    }
    for (uint32_t j = 0; j < jointCount; ++j)
      if (j != largest) others += mesh.weights[v][int(j)];
    mesh.weights[v][int(largest)] = 1.0f - others;
  }
}

void addStretchTargets(MeshData& sphere, float stretchY, float bulgeXZ) {
  const glm::vec3 scales[2] = {glm::vec3(1.0f, 1.0f + stretchY, 1.0f),
                               glm::vec3(1.0f + bulgeXZ, 1.0f, 1.0f + bulgeXZ)};
  for (const glm::vec3& scale : scales) {
    MorphTargetData target;
    for (size_t v = 0; v < sphere.positions.size(); ++v) {
      const glm::vec3 p = sphere.positions[v], n = sphere.normals[v];
      target.positions.push_back(p * scale - p);
      // An ellipsoid's normal: the sphere's through the inverse transpose.
      target.normals.push_back(glm::normalize(n / scale) - n);
    }
    sphere.targets.push_back(std::move(target));
  }
}

}  // namespace postfx::demo::scene_gen
