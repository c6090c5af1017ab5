// Accessor decoding: byte-range checks, component decoding (normalized
// integers per the glTF 2.0 spec, section 3.11), strides and sparse storage.
// Reads go through memcpy, so unaligned offsets decode correctly (they are
// not rejected).
#include "scene/gltf_internal.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace postfx::demo::gltf {
namespace {

const char* typeName(int type) {
  switch (type) {
    case TINYGLTF_TYPE_SCALAR: return "SCALAR";
    case TINYGLTF_TYPE_VEC2: return "VEC2";
    case TINYGLTF_TYPE_VEC3: return "VEC3";
    case TINYGLTF_TYPE_VEC4: return "VEC4";
    case TINYGLTF_TYPE_MAT2: return "MAT2";
    case TINYGLTF_TYPE_MAT3: return "MAT3";
    case TINYGLTF_TYPE_MAT4: return "MAT4";
    default: return "an unknown type";
  }
}

uint32_t componentsOf(int type) {
  switch (type) {
    case TINYGLTF_TYPE_SCALAR: return 1;
    case TINYGLTF_TYPE_VEC2: return 2;
    case TINYGLTF_TYPE_VEC3: return 3;
    case TINYGLTF_TYPE_VEC4: return 4;
    case TINYGLTF_TYPE_MAT4: return 16;
    default: return 0;  // MAT2/MAT3 are used by nothing the demo reads
  }
}

uint32_t componentSize(int componentType) {
  switch (componentType) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return 1;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return 2;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
    case TINYGLTF_COMPONENT_TYPE_FLOAT: return 4;
    default: return 0;
  }
}

// 0 when the combination is not a glTF encoding (e.g. normalized float).
uint32_t encodingOf(int componentType, bool normalized) {
  switch (componentType) {
    case TINYGLTF_COMPONENT_TYPE_FLOAT: return normalized ? 0u : uint32_t(kF32);
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return normalized ? kU8N : kU8;
    case TINYGLTF_COMPONENT_TYPE_BYTE: return normalized ? kS8N : kS8;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return normalized ? kU16N : kU16;
    case TINYGLTF_COMPONENT_TYPE_SHORT: return normalized ? kS16N : kS16;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: return normalized ? 0u : uint32_t(kU32);
    default: return 0;
  }
}

std::string encodingNames(uint32_t encodings) {
  static const char* const names[] = {"float",          "unsigned byte",  "normalized unsigned byte",
                                      "byte",           "normalized byte", "unsigned short",
                                      "normalized unsigned short", "short", "normalized short",
                                      "unsigned int"};
  std::string out;
  for (uint32_t bit = 0; bit < 10; ++bit) {
    if (!(encodings & (1u << bit))) continue;
    if (!out.empty()) out += ", ";
    out += names[bit];
  }
  return out.empty() ? "an invalid component type" : out;
}

// One component at p, decoded per its encoding (spec: signed normalized
// values map to max(c / MAX, -1.0)).
template <typename T>
T load(const uint8_t* p) {
  T v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

double decodeComponent(const uint8_t* p, uint32_t encoding) {
  switch (encoding) {
    case kF32: return load<float>(p);
    case kU8: return load<uint8_t>(p);
    case kU8N: return load<uint8_t>(p) / 255.0;
    case kS8: return load<int8_t>(p);
    case kS8N: return std::max(load<int8_t>(p) / 127.0, -1.0);
    case kU16: return load<uint16_t>(p);
    case kU16N: return load<uint16_t>(p) / 65535.0;
    case kS16: return load<int16_t>(p);
    case kS16N: return std::max(load<int16_t>(p) / 32767.0, -1.0);
    case kU32: return load<uint32_t>(p);
    default: return 0.0;
  }
}

// Checks that [offset, offset + stride*(count-1) + elementSize) lies in the
// buffer view `viewIndex`, and returns the view's first byte.
Result<const uint8_t*> viewRange(const Context& ctx, const std::string& where, const char* part,
                                 int viewIndex, uint64_t offset, uint64_t stride, uint64_t count,
                                 uint64_t elementSize) {
  const auto& m = ctx.model;
  if (viewIndex < 0 || size_t(viewIndex) >= m.bufferViews.size())
    return fail(ctx, where, std::string(part) + "refers to missing buffer view " + std::to_string(viewIndex));
  const tinygltf::BufferView& view = m.bufferViews[size_t(viewIndex)];
  if (view.buffer < 0 || size_t(view.buffer) >= m.buffers.size())
    return fail(ctx, named("bufferView", size_t(viewIndex)),
                "refers to missing buffer " + std::to_string(view.buffer));
  const uint64_t bufferSize = m.buffers[size_t(view.buffer)].data.size();
  if (uint64_t(view.byteOffset) + view.byteLength > bufferSize)
    return fail(ctx, named("bufferView", size_t(viewIndex)),
                "bytes [" + std::to_string(view.byteOffset) + ", " +
                    std::to_string(uint64_t(view.byteOffset) + view.byteLength) + ") lie outside buffer " +
                    std::to_string(view.buffer) + " of " + std::to_string(bufferSize) + " bytes");
  // count <= byteLength first, so that stride * count cannot overflow.
  const uint64_t end = count == 0 || count > view.byteLength ? UINT64_MAX
                                                             : offset + stride * (count - 1) + elementSize;
  if (end > view.byteLength)
    return fail(ctx, where,
                std::string(part) + std::to_string(count) + " elements of " + std::to_string(elementSize) +
                    " bytes (stride " + std::to_string(stride) + ") from offset " + std::to_string(offset) +
                    " do not fit buffer view " + std::to_string(viewIndex) + " of " +
                    std::to_string(view.byteLength) + " bytes");
  return m.buffers[size_t(view.buffer)].data.data() + view.byteOffset;
}

uint64_t strideOf(const Context& ctx, const tinygltf::Accessor& a) {
  const uint64_t element = uint64_t(componentSize(a.componentType)) * componentsOf(a.type);
  if (a.bufferView < 0 || size_t(a.bufferView) >= ctx.model.bufferViews.size()) return element;
  const size_t s = ctx.model.bufferViews[size_t(a.bufferView)].byteStride;
  return s == 0 ? element : s;
}

// Decodes the whole accessor (validated layout) into count*components doubles
// and hands each (element, component, value) to `put`.
template <typename Put>
Status decode(const Context& ctx, int index, uint32_t encoding, Put put) {
  const tinygltf::Accessor& a = ctx.model.accessors[size_t(index)];
  const uint32_t comps = componentsOf(a.type), csize = componentSize(a.componentType);
  const std::string where = named("accessor", size_t(index));
  if (a.bufferView >= 0) {
    const uint64_t stride = strideOf(ctx, a);
    auto base = viewRange(ctx, where, "", a.bufferView, a.byteOffset, stride, a.count, comps * csize);
    if (!base.ok()) return base.error();
    const uint8_t* p = *base + a.byteOffset;
    for (size_t e = 0; e < a.count; ++e)
      for (uint32_t c = 0; c < comps; ++c) put(e, c, decodeComponent(p + e * stride + c * csize, encoding));
  } else {
    for (size_t e = 0; e < a.count; ++e)
      for (uint32_t c = 0; c < comps; ++c) put(e, c, 0.0);
  }
  if (!a.sparse.isSparse) return okStatus();
  const auto& sp = a.sparse;
  const uint32_t isize = componentSize(sp.indices.componentType);
  auto indices = viewRange(ctx, where, "sparse indices: ", sp.indices.bufferView,
                           uint64_t(sp.indices.byteOffset), isize, uint64_t(sp.count), isize);
  if (!indices.ok()) return indices.error();
  auto values = viewRange(ctx, where, "sparse values: ", sp.values.bufferView, uint64_t(sp.values.byteOffset),
                          comps * csize, uint64_t(sp.count), comps * csize);
  if (!values.ok()) return values.error();
  const uint32_t indexEncoding = encodingOf(sp.indices.componentType, false);
  const uint8_t* ip = *indices + sp.indices.byteOffset;
  const uint8_t* vp = *values + sp.values.byteOffset;
  int64_t previous = -1;
  for (size_t k = 0; k < size_t(sp.count); ++k) {
    const auto target = int64_t(decodeComponent(ip + k * isize, indexEncoding));
    if (target >= int64_t(a.count))
      return fail(ctx, where, "sparse index " + std::to_string(k) + " is " + std::to_string(target) +
                                  ", not below the accessor's count " + std::to_string(a.count));
    if (target <= previous)
      return fail(ctx, where, "sparse indices are not strictly increasing (index " + std::to_string(k) + " is " +
                                  std::to_string(target) + " after " + std::to_string(previous) + ")");
    previous = target;
    for (uint32_t c = 0; c < comps; ++c)
      put(size_t(target), c, decodeComponent(vp + (k * comps + c) * csize, encoding));
  }
  return okStatus();
}

// Type/encoding checks of a use; returns the accessor's encoding.
Result<uint32_t> checkUse(const Context& ctx, int index, const AccessorUse& use) {
  if (index < 0 || size_t(index) >= ctx.model.accessors.size())
    return fail(ctx, use.user, std::string(use.semantic) + " refers to missing accessor " + std::to_string(index));
  const tinygltf::Accessor& a = ctx.model.accessors[size_t(index)];
  const std::string where = named("accessor", size_t(index));
  const uint32_t encoding = encodingOf(a.componentType, a.normalized);
  if (a.type != use.type || !(encoding & use.encodings))
    return fail(ctx, where,
                std::string(use.semantic) + " (used by " + use.user + ") must be " + typeName(use.type) + " of " +
                    encodingNames(use.encodings) + ", not " + typeName(a.type) + " of " +
                    encodingNames(encoding));
  POSTFX_TRY(checkAccessorLayout(ctx, size_t(index)));
  return encoding;
}

}  // namespace

Status checkAccessorLayout(const Context& ctx, size_t index) {
  const tinygltf::Accessor& a = ctx.model.accessors[index];
  const std::string where = named("accessor", index);
  const uint32_t csize = componentSize(a.componentType), comps = componentsOf(a.type);
  if (csize == 0 || encodingOf(a.componentType, a.normalized) == 0)
    return fail(ctx, where, "component type " + std::to_string(a.componentType) +
                                (a.normalized ? " (normalized)" : "") + " is not a glTF component type");
  if (comps == 0) return fail(ctx, where, std::string("type ") + typeName(a.type) + " is not supported");
  if (a.count == 0) return fail(ctx, where, "count is 0 (glTF requires at least 1)");
  const uint64_t element = uint64_t(csize) * comps;
  if (a.bufferView >= 0) {
    const uint64_t stride = strideOf(ctx, a);
    if (stride < element || stride % csize != 0)
      return fail(ctx, where, "byteStride " + std::to_string(stride) + " of buffer view " +
                                  std::to_string(a.bufferView) + " is below the element size " +
                                  std::to_string(element) + " or not a multiple of the component size");
    POSTFX_TRY(viewRange(ctx, where, "", a.bufferView, a.byteOffset, stride, a.count, element));
  }
  if (a.sparse.isSparse) {
    const auto& sp = a.sparse;
    if (sp.count < 1 || size_t(sp.count) > a.count)
      return fail(ctx, where, "sparse count " + std::to_string(sp.count) + " is not in [1, " +
                                  std::to_string(a.count) + "]");
    const int ict = sp.indices.componentType;
    if (ict != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE && ict != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
        ict != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
      return fail(ctx, where, "sparse indices component type " + std::to_string(ict) +
                                  " is not unsigned byte/short/int");
    if (sp.indices.byteOffset < 0 || sp.values.byteOffset < 0)
      return fail(ctx, where, "sparse byteOffset is negative");
    POSTFX_TRY(viewRange(ctx, where, "sparse indices: ", sp.indices.bufferView, uint64_t(sp.indices.byteOffset),
                         componentSize(ict), uint64_t(sp.count), componentSize(ict)));
    POSTFX_TRY(viewRange(ctx, where, "sparse values: ", sp.values.bufferView, uint64_t(sp.values.byteOffset),
                         element, uint64_t(sp.count), element));
  }
  return okStatus();
}

Result<std::vector<float>> readFloats(const Context& ctx, int index, const AccessorUse& use) {
  auto encoding = checkUse(ctx, index, use);
  if (!encoding.ok()) return encoding.error();
  const uint32_t comps = componentsOf(use.type);
  std::vector<float> out(ctx.model.accessors[size_t(index)].count * comps);
  POSTFX_TRY(decode(ctx, index, *encoding,
                    [&](size_t e, uint32_t c, double v) { out[e * comps + c] = float(v); }));
  return out;
}

Result<std::vector<uint32_t>> readUints(const Context& ctx, int index, const AccessorUse& use) {
  auto encoding = checkUse(ctx, index, use);
  if (!encoding.ok()) return encoding.error();
  const uint32_t comps = componentsOf(use.type);
  std::vector<uint32_t> out(ctx.model.accessors[size_t(index)].count * comps);
  POSTFX_TRY(decode(ctx, index, *encoding,
                    [&](size_t e, uint32_t c, double v) { out[e * comps + c] = uint32_t(v); }));
  return out;
}

size_t accessorCount(const Context& ctx, int index) { return ctx.model.accessors[size_t(index)].count; }

Status requireFinite(const Context& ctx, int index, const std::vector<float>& values, uint32_t components,
                     const char* semantic) {
  for (size_t i = 0; i < values.size(); ++i)
    if (!std::isfinite(values[i]))
      return fail(ctx, named("accessor", size_t(index)),
                  std::string(semantic) + " element " + std::to_string(i / components) + " component " +
                      std::to_string(i % components) + " is NaN or infinite");
  return okStatus();
}

uint32_t positionEncodings(const Context& ctx, bool morphTarget) {
  if (!ctx.quantized) return kF32;
  // KHR_mesh_quantization: targets may use signed types only.
  return morphTarget ? (kF32 | kS8 | kS8N | kS16 | kS16N) : (kF32 | kS8 | kS8N | kU8 | kU8N | kS16 | kS16N | kU16 | kU16N);
}

uint32_t normalEncodings(const Context& ctx) { return ctx.quantized ? (kF32 | kS8N | kS16N) : kF32; }

uint32_t texcoordEncodings(const Context& ctx) {
  const uint32_t core = kF32 | kU8N | kU16N;
  return ctx.quantized ? (core | kS8 | kS8N | kU8 | kS16 | kS16N | kU16) : core;
}

}  // namespace postfx::demo::gltf
