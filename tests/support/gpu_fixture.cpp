#include "support/gpu_fixture.hpp"
#include "support/reused_chain.hpp"

namespace postfx::testing {

Registry& testRegistry() {
  static Registry registry = [] {
    Registry r = Registry::withBuiltins();
    r.addSearchPath(POSTFX_TEST_EFFECTS_DIR);
    return r;
  }();
  return registry;
}

Image roundTrip(Device& device, const Image& input) {
  auto tex = device.createTexture({input.width, input.height, input.format});
  if (!tex) {
    ADD_FAILURE() << tex.error().describe();
    return {};
  }
  Image out(input.width, input.height, input.format);
  auto up = device.upload(*tex, input.bytes);
  auto down = device.download(*tex, out.bytes);
  device.destroyTexture(*tex);
  if (!up || !down) {
    ADD_FAILURE() << (!up ? up.error().describe() : down.error().describe());
    return {};
  }
  return out;
}

Image runChain(Device& device, Registry& registry, const Image& input, const std::vector<EffectStep>& steps,
               std::optional<Format> outputFormat) {
  ChainOptions options;
  options.outputFormat = outputFormat;
  return runChainWith(device, registry, input, steps, options);
}

Image runChainWith(Device& device, Registry& registry, const Image& input, const std::vector<EffectStep>& steps,
                   const ChainOptions& options) {
  Chain chain(device, registry, options);
  for (const auto& step : steps) {
    auto h = chain.insert(step.name, step.params);
    if (!h) {
      ADD_FAILURE() << "insert " << step.name << ": " << h.error().describe();
      return {};
    }
  }
  return applyOnce(device, chain, input);
}

}  // namespace postfx::testing

namespace postfx::testing {

TextureHandle BackendTest::upload(const Image& img) {
  auto t = device().createTexture({img.width, img.height, img.format});
  if (!t) {
    ADD_FAILURE() << t.error().describe();
    return {};
  }
  if (auto s = device().upload(*t, img.bytes); !s) ADD_FAILURE() << s.error().describe();
  return *t;
}

Image BackendTest::download(TextureHandle texture) {
  auto d = device().describe(texture);
  if (!d) {
    ADD_FAILURE() << d.error().describe();
    return {};
  }
  Image img(d->width, d->height, d->format);
  if (auto s = device().download(texture, img.bytes); !s) {
    ADD_FAILURE() << s.error().describe();
    return {};
  }
  return img;
}

}  // namespace postfx::testing
