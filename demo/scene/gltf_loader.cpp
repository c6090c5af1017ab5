// loadGltf: the file (extension, existence, the .glb container), tinygltf's
// parse (its errors and exceptions surfaced with the file name), then
// validation and conversion (gltf_validate*.cpp, gltf_convert.cpp,
// gltf_mesh.cpp, gltf_animations.cpp).
#include "scene/gltf_loader.hpp"

#include "scene/gltf_internal.hpp"

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>

namespace postfx::demo {
namespace gltf {

Error fail(const Context& ctx, const std::string& where, const std::string& message, ErrorCode code) {
  return makeError(code, ctx.file + ": " + where + ": " + message);
}

std::string named(const char* kind, size_t index) { return std::string(kind) + " " + std::to_string(index); }

}  // namespace gltf

namespace {

using gltf::Context;

// Files tinygltf looked for and did not find (buffers; images too, which it
// only warns about).
struct FsLog {
  std::vector<std::string> missing;
};

bool fileExists(const std::string& path, void* user) {
  const bool ok = tinygltf::FileExists(path, nullptr);
  if (!ok) static_cast<FsLog*>(user)->missing.push_back(path);
  return ok;
}
std::string expandPath(const std::string& path, void*) { return tinygltf::ExpandFilePath(path, nullptr); }
bool readWholeFile(std::vector<unsigned char>* out, std::string* err, const std::string& path, void*) {
  return tinygltf::ReadWholeFile(out, err, path, nullptr);
}
bool writeWholeFile(std::string* err, const std::string&, const std::vector<unsigned char>&, void*) {
  if (err) *err = "the demo's loader writes no files";
  return false;
}

std::string oneLine(std::string s) {
  while (!s.empty() && (s.back() == '\n' || s.back() == '\r')) s.pop_back();
  std::replace(s.begin(), s.end(), '\n', ';');
  return s;
}

uint32_t readU32(const std::vector<unsigned char>& b, size_t at) {
  uint32_t v;
  std::memcpy(&v, b.data() + at, 4);
  return v;  // glTF is little-endian, as is every platform the demo builds for
}

// The GLB container (glTF 2.0 section 4.4), checked before tinygltf sees it:
// header, declared length == file size, chunks inside the file.
Status checkGlb(const std::string& file, const std::vector<unsigned char>& b) {
  auto bad = [&](const std::string& m) { return makeError(ErrorCode::ParseError, file + ": glb: " + m); };
  if (b.size() < 20) return bad("truncated: " + std::to_string(b.size()) + " bytes, a header needs 20");
  if (std::memcmp(b.data(), "glTF", 4) != 0) return bad("magic is not 'glTF'");
  if (readU32(b, 4) != 2) return bad("container version " + std::to_string(readU32(b, 4)) + " is not 2");
  const uint64_t length = readU32(b, 8);
  if (length != b.size())
    return bad((length > b.size() ? "truncated: header says " : "header says ") + std::to_string(length) +
               " bytes, the file has " + std::to_string(b.size()));
  uint64_t at = 12;
  for (int chunk = 0; at < length; ++chunk) {
    if (at + 8 > length) return bad("truncated: chunk " + std::to_string(chunk) + " header runs past the end");
    const uint64_t chunkLength = readU32(b, size_t(at));
    const uint32_t type = readU32(b, size_t(at) + 4);
    if (at + 8 + chunkLength > length)
      return bad("truncated: chunk " + std::to_string(chunk) + " of " + std::to_string(chunkLength) +
                 " bytes runs past the end of the file");
    if (chunk == 0 && type != 0x4E4F534Au) return bad("chunk 0 is not JSON");
    if (chunk == 1 && type != 0x004E4942u) return bad("chunk 1 is not BIN");
    at += 8 + chunkLength;
  }
  return okStatus();
}

// tinygltf's parse into `model`, with the file's bytes already read.
Status parse(const std::string& file, bool binary, const std::vector<unsigned char>& bytes,
             tinygltf::Model& model) {
  FsLog log;
  tinygltf::TinyGLTF loader;
  loader.SetFsCallbacks({&fileExists, &expandPath, &readWholeFile, &writeWholeFile, &log});
  const std::string baseDir = std::filesystem::path(file).parent_path().string();
  std::string err, warn;
  bool ok = false;
  try {
    ok = binary ? loader.LoadBinaryFromMemory(&model, &err, &warn, bytes.data(), unsigned(bytes.size()), baseDir)
                : loader.LoadASCIIFromString(&model, &err, &warn, reinterpret_cast<const char*>(bytes.data()),
                                             unsigned(bytes.size()), baseDir);
  } catch (const std::exception& e) {
    return makeError(ErrorCode::ParseError, file + ": tinygltf failed: " + oneLine(e.what()));
  } catch (...) {
    return makeError(ErrorCode::ParseError, file + ": tinygltf failed with an unknown exception");
  }
  if (ok) return okStatus();
  // A buffer whose file is missing stops the parse at that buffer, so the
  // buffers parsed so far give its index.
  if (!log.missing.empty() && err.find("not found") != std::string::npos)
    return makeError(ErrorCode::FileNotFound, file + ": buffer " + std::to_string(model.buffers.size()) +
                                                  ": file '" + log.missing.back() + "' not found (tinygltf: " +
                                                  oneLine(err) + ")");
  if (err.find("File size mismatch") != std::string::npos)  // a .bin shorter than its byteLength
    return makeError(ErrorCode::ParseError, file + ": buffer " + std::to_string(model.buffers.size()) +
                                                ": file is truncated (tinygltf: " + oneLine(err) + ")");
  return makeError(ErrorCode::ParseError, file + ": tinygltf: " + oneLine(err.empty() ? "failed" : err));
}

Status checkRoots(const Context& ctx, int sceneIndex, const std::vector<int>& parents) {
  const auto& roots = ctx.model.scenes[size_t(sceneIndex)].nodes;
  const std::string where = gltf::named("scene", size_t(sceneIndex));
  for (size_t i = 0; i < roots.size(); ++i) {
    const int r = roots[i];
    if (r < 0 || size_t(r) >= parents.size())
      return gltf::fail(ctx, where, "root " + std::to_string(i) + " refers to missing node " + std::to_string(r));
    if (parents[size_t(r)] != -1)
      return gltf::fail(ctx, where, "root node " + std::to_string(r) + " is a child of node " +
                                        std::to_string(parents[size_t(r)]));
    if (std::find(roots.begin(), roots.begin() + long(i), r) != roots.begin() + long(i))
      return gltf::fail(ctx, where, "lists root node " + std::to_string(r) + " twice");
  }
  return okStatus();
}

Result<Scene> convert(const Context& ctx) {
  const auto& m = ctx.model;
  POSTFX_TRY(gltf::validateDocument(ctx));
  std::vector<int> parents;
  POSTFX_TRY(gltf::validateNodeGraph(ctx, parents));
  auto sceneIndex = gltf::chooseScene(ctx);
  if (!sceneIndex.ok()) return sceneIndex.error();
  POSTFX_TRY(checkRoots(ctx, *sceneIndex, parents));

  Scene scene;
  scene.path = ctx.file;
  scene.roots = m.scenes[size_t(*sceneIndex)].nodes;
  for (size_t i = 0; i < m.images.size(); ++i) {
    auto image = gltf::convertImage(ctx, i);
    if (!image.ok()) return image.error();
    scene.images.push_back(std::move(*image));
  }
  for (size_t i = 0; i < m.materials.size(); ++i) {
    auto material = gltf::convertMaterial(ctx, i);
    if (!material.ok()) return material.error();
    scene.materials.push_back(std::move(*material));
  }
  for (size_t i = 0; i < m.meshes.size(); ++i) {
    auto mesh = gltf::convertMesh(ctx, i);
    if (!mesh.ok()) return mesh.error();
    scene.meshes.push_back(std::move(*mesh));
  }
  for (size_t i = 0; i < m.nodes.size(); ++i) {
    scene.nodes.push_back(gltf::convertNode(ctx, i));
    scene.nodes.back().parent = parents[i];
  }
  for (size_t i = 0; i < m.cameras.size(); ++i) scene.cameras.push_back(gltf::convertCamera(ctx, i));
  for (size_t i = 0; i < m.skins.size(); ++i) {
    auto skin = gltf::convertSkin(ctx, i);
    if (!skin.ok()) return skin.error();
    scene.skins.push_back(std::move(*skin));
  }
  POSTFX_TRY(gltf::checkSkinnedJoints(ctx, scene));
  for (size_t i = 0; i < m.animations.size(); ++i) {
    auto animation = gltf::convertAnimation(ctx, i, scene);
    if (!animation.ok()) return animation.error();
    scene.animations.push_back(std::move(*animation));
  }
  return scene;
}

bool uses(const tinygltf::Model& m, const char* extension) {
  auto has = [&](const std::vector<std::string>& list) {
    return std::find(list.begin(), list.end(), extension) != list.end();
  };
  return has(m.extensionsUsed) || has(m.extensionsRequired);
}

}  // namespace

Result<Scene> loadGltf(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  if (ext != ".gltf" && ext != ".glb")
    return makeError(ErrorCode::WrongExtension, path + ": not a glTF file (the extension must be .gltf or .glb)");
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) return makeError(ErrorCode::FileNotFound, path + ": file not found");
  std::ifstream in(path, std::ios::binary);
  std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (!in.good() && !in.eof()) return makeError(ErrorCode::FileNotFound, path + ": could not be read");
  if (bytes.size() > UINT32_MAX) return makeError(ErrorCode::ParseError, path + ": larger than 4 GiB");
  const bool binary = ext == ".glb";
  if (binary) POSTFX_TRY(checkGlb(path, bytes));

  tinygltf::Model model;
  POSTFX_TRY(parse(path, binary, bytes, model));
  const Context ctx{model, path, uses(model, "KHR_mesh_quantization")};
  try {
    return convert(ctx);
  } catch (const std::exception& e) {  // allocation failure on absurd counts
    return makeError(ErrorCode::ParseError, path + ": " + e.what());
  }
}

}  // namespace postfx::demo
