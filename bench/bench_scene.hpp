// Scene buffers for the effects that read them (docs/architecture.md, "Scene
// buffers"): a synthetic scene the size of the colour image — a ground plane
// receding to the top of the frame, a box standing in front of it, sky in
// the top sixth — so depth and normal edges, circles of confusion and motion
// vary across the image the way a render's would. Generated once per size.
#pragma once

#include "bench_frame.hpp"
#include "postfx/image.hpp"

namespace postfx::bench {

struct SceneImages {
  Image depth;     // RGBA32F, .r = linear view depth (0 = sky)
  Image normals;   // RGBA16F, .xyz = unit normal
  Image velocity;  // RGBA16F, .xy = motion in pixels (camera pan, the box moving faster)
  Image masks;     // RGBA8, r heat (a band of ground), g plasma glass (the box), b fire (a strip below it)
};

const SceneImages& sceneImages(Size size);

}  // namespace postfx::bench
