// A bounding volume hierarchy over triangles, built on the CPU with the surface area heuristic (binned SAH,
// Wald 2007, "On fast Construction of SAH-based Bounding Volume Hierarchies"), flattened depth-first so that
// the GPU traverses the very array the CPU built (shaders/lib/bvh_traversal.glsl).
#pragma once

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "trace_constants.h"

namespace wrinkle {

// 32 bytes, std430 {vec3 min; int first; vec3 max; int count;}. count > 0: a leaf holding triangles
// [first, first + count); count == 0: an inner node whose children are nodes `first` and `first + 1`.
struct BvhNode {
    glm::vec3 min{0.0f};
    std::int32_t first = 0;
    glm::vec3 max{0.0f};
    std::int32_t count = 0;
};
static_assert(sizeof(BvhNode) == 32);

struct Bvh {
    std::vector<BvhNode> nodes;             // nodes[0] is the root (absent for an empty scene)
    std::vector<std::uint32_t> triangleOrder; // leaf slot -> the caller's triangle index
    int depth = 0;                          // the longest root-to-leaf path, in nodes
};

// The traversal stacks (CPU and GPU) hold this many nodes; the build makes leaves rather than go deeper.
inline constexpr int kBvhMaxDepth = WRINKLE_BVH_STACK;

struct BvhBuildOptions {
    int bins = 16;
    int maxLeafTriangles = 4;
    float traversalCost = 1.0f;    // SAH cost of visiting a node, relative to one triangle test
};

// `corners`: three points per triangle. Degenerate triangles are kept (they are never hit).
Bvh buildBvh(const std::vector<glm::vec3>& corners, const BvhBuildOptions& options = {});

// The SAH cost of a built tree (traversal cost per inner node and one per triangle, area-weighted):
// what the tests compare against a median split.
float sahCost(const Bvh& bvh, float traversalCost = 1.0f);

} // namespace wrinkle
