// The node hierarchy must be a forest (glTF 2.0 3.5.3: no node has two
// parents, no cycles), and the scene to render must exist and have roots.
#include "scene/gltf_internal.hpp"

namespace postfx::demo::gltf {

Status validateNodeGraph(const Context& ctx, std::vector<int>& parents) {
  const auto& nodes = ctx.model.nodes;
  parents.assign(nodes.size(), -1);
  for (size_t i = 0; i < nodes.size(); ++i) {
    for (const int child : nodes[i].children) {
      if (child < 0 || size_t(child) >= nodes.size())
        return fail(ctx, named("node", i), "child " + std::to_string(child) + " does not exist (the file has " +
                                               std::to_string(nodes.size()) + " nodes)");
      if (size_t(child) == i) return fail(ctx, named("node", i), "is its own child (a cycle)");
      if (parents[size_t(child)] != -1)
        return fail(ctx, named("node", size_t(child)),
                    "has two parents (nodes " + std::to_string(parents[size_t(child)]) + " and " +
                        std::to_string(i) + ")");
      parents[size_t(child)] = int(i);
    }
  }
  // With one parent each, a cycle is a parent chain longer than the node count.
  for (size_t i = 0; i < nodes.size(); ++i) {
    int at = parents[i];
    for (size_t steps = 0; at != -1; ++steps) {
      if (size_t(at) == i || steps > nodes.size())
        return fail(ctx, named("node", i), "is its own ancestor (a cycle through node " + std::to_string(at) + ")");
      at = parents[size_t(at)];
    }
  }
  return okStatus();
}

Result<int> chooseScene(const Context& ctx) {
  const auto& m = ctx.model;
  if (m.scenes.empty()) return fail(ctx, "scenes", "the file has no scene: nothing to render");
  const int chosen = m.defaultScene >= 0 ? m.defaultScene : 0;
  if (size_t(chosen) >= m.scenes.size())
    return fail(ctx, "scene", "default scene " + std::to_string(chosen) + " does not exist (the file has " +
                                  std::to_string(m.scenes.size()) + ")");
  if (m.scenes[size_t(chosen)].nodes.empty())
    return fail(ctx, named("scene", size_t(chosen)), "has no nodes: nothing to render");
  return chosen;
}

}  // namespace postfx::demo::gltf
