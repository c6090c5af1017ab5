// One "resources" entry of an effect file (format in docs/effect-files.md).
#include "effects/resource_description.hpp"

#include "postfx/format.hpp"
#include "postfx/generators.hpp"

namespace postfx {
namespace {

using json = nlohmann::ordered_json;

// An integer key of a resource in [lo, hi], or `fallback` when absent.
Result<uint32_t> resourceInt(const json& value, const std::string& rp, const char* key, int64_t lo, int64_t hi,
                             uint32_t fallback, const LocatedError& error) {
  if (!value.contains(key)) return fallback;
  const json& v = value[key];
  if (!v.is_number_integer() || v.get<int64_t>() < lo || v.get<int64_t>() > hi)
    return error(rp + "/" + key, std::string("'") + key + "' must be an integer in [" + std::to_string(lo) + ", " +
                                     std::to_string(hi) + "]");
  return uint32_t(v.get<int64_t>());
}

// A string key of a resource.
Result<std::string> resourceString(const json& value, const std::string& rp, const char* key, const LocatedError& error) {
  if (!value.contains(key)) return error(rp, std::string("missing required key '") + key + "'");
  if (!value[key].is_string()) return error(rp + "/" + key, std::string("'") + key + "' must be a string");
  return value[key].get<std::string>();
}

// A file-backed resource: {"generator": g, "file": "<file parameter>"}; its
// size comes from the file, its format is rgba32f (the table's header holds
// sizes up to 65536, past fp16's range).
Result<ResourceDesc> parseFileResource(ResourceDesc r, const Generator& gen, const json& value, const std::string& rp,
                                       const LocatedError& error) {
  auto file = resourceString(value, rp, "file", error);
  if (!file) return file.error();
  r.fileParam = *file;
  for (const char* k : {"width", "height", "period", "octaves", "seed"})
    if (value.contains(k))
      return error(rp + "/" + k, "generator '" + r.generator + "' takes its size from the file: no '" + k + "'");
  if (value.contains("format") && value["format"] != "rgba32f")
    return error(rp + "/format", "generator '" + r.generator + "' makes rgba32f tables");
  auto table = gen.load("");
  if (!table) return table.error();
  r.width = table->width, r.height = table->height, r.format = Format::RGBA32F;
  return r;
}

}  // namespace

Result<ResourceDesc> parseResource(const std::string& key, const json& value, const std::string& rp,
                                   const LocatedError& error) {
  ResourceDesc r;
  r.name = key;
  auto g = resourceString(value, rp, "generator", error);
  if (!g) return g.error();
  r.generator = *g;
  const Generator* gen = findGenerator(r.generator);
  if (!gen) return error(rp + "/generator", "unknown generator '" + r.generator + "'");
  if (gen->load) return parseFileResource(std::move(r), *gen, value, rp, error);
  if (value.contains("file")) return error(rp + "/file", "generator '" + r.generator + "' reads no file");
  auto w = resourceInt(value, rp, "width", 2, kMaxResourceSide, r.width, error);
  if (!w) return w.error();
  r.width = *w;
  if (!gen->twoDimensional && value.contains("height") && value["height"] != 1)
    return error(rp + "/height", "generator '" + r.generator + "' makes a width x 1 lookup: 'height' must be 1");
  auto h = resourceInt(value, rp, "height", 1, kMaxResourceSide, r.height, error);
  if (!h) return h.error();
  r.height = *h;
  if (uint64_t(r.width) * r.height > kMaxResourceTexels)
    return error(rp, "resource '" + key + "' is " + std::to_string(r.width) + "x" + std::to_string(r.height) +
                         ": more than " + std::to_string(kMaxResourceTexels) + " texels");
  if (value.contains("format")) {
    auto f = resourceString(value, rp, "format", error);
    if (!f) return f.error();
    const auto format = parseFormat(*f);
    if (format != Format::RGBA16F && format != Format::RGBA32F)
      return error(rp + "/format", "a resource's format must be 'rgba16f' or 'rgba32f', not '" + *f + "'");
    r.format = *format;
  }
  for (const char* k : {"period", "octaves", "seed"})
    if (value.contains(k) && !gen->noiseSettings)
      return error(rp + "/" + k, "generator '" + r.generator + "' takes no '" + k + "'");
  if (!gen->noiseSettings) return r;
  auto period = resourceInt(value, rp, "period", 1, kMaxResourceSide, r.period, error);
  if (!period) return period.error();
  auto octaves = resourceInt(value, rp, "octaves", 1, kMaxNoiseOctaves, r.octaves, error);
  if (!octaves) return octaves.error();
  auto seed = resourceInt(value, rp, "seed", 0, 0xffffffffLL, r.seed, error);
  if (!seed) return seed.error();
  r.period = *period, r.octaves = *octaves, r.seed = *seed;
  // The finest octave's lattice must divide the map, or it would not tile.
  const uint64_t finest = uint64_t(r.period) << (r.octaves - 1);
  if (r.width % finest != 0 || r.height % finest != 0)
    return error(value.contains("period") ? rp + "/period" : rp,
                 "period " + std::to_string(r.period) + " x 2^(octaves - 1) = " + std::to_string(finest) +
                     " lattice cells must divide the size " + std::to_string(r.width) + "x" + std::to_string(r.height) +
                     " (the map would not tile)");
  return r;
}

}  // namespace postfx
