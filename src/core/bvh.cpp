// Binned SAH build (Wald 2007): per node, the centroids are binned along each axis and the cheapest of the
// bins - 1 planes by surface area heuristic is taken; a node becomes a leaf when no split beats testing its
// triangles, when it holds few enough, or at kBvhMaxDepth.
#include "core/bvh.h"

#include <algorithm>
#include <limits>

namespace wrinkle {
namespace {

struct Box {
    glm::vec3 lo{std::numeric_limits<float>::max()};
    glm::vec3 hi{-std::numeric_limits<float>::max()};
    void grow(glm::vec3 p) { lo = glm::min(lo, p), hi = glm::max(hi, p); }
    void grow(const Box& b) { lo = glm::min(lo, b.lo), hi = glm::max(hi, b.hi); }
    bool empty() const { return lo.x > hi.x; }
    float area() const {
        if (empty()) return 0.0f;
        glm::vec3 d = hi - lo;
        return 2.0f * (d.x * d.y + d.y * d.z + d.z * d.x);
    }
};

struct Builder {
    const std::vector<glm::vec3>& corners;
    BvhBuildOptions options;
    std::vector<Box> boxes;
    std::vector<glm::vec3> centroids;
    std::vector<std::uint32_t> order;
    std::vector<BvhNode> nodes;
    int depth = 0;

    struct Split {
        int axis = -1;
        float position = 0.0f;
        float cost = std::numeric_limits<float>::max();
    };

    Split bestSplit(std::uint32_t first, std::uint32_t count, const Box& centroidBox) const {
        Split best;
        const int bins = options.bins;
        for (int axis = 0; axis < 3; ++axis) {
            float lo = centroidBox.lo[axis], hi = centroidBox.hi[axis];
            if (!(hi > lo)) continue;
            std::vector<Box> binBoxes(static_cast<std::size_t>(bins));
            std::vector<int> binCounts(std::size_t(bins), 0);
            float scale = float(bins) / (hi - lo);
            for (std::uint32_t i = first; i < first + count; ++i) {
                std::uint32_t t = order[i];
                int b = std::min(bins - 1, int((centroids[t][axis] - lo) * scale));
                binBoxes[std::size_t(b)].grow(boxes[t]);
                ++binCounts[std::size_t(b)];
            }
            // Sweep from the right, then from the left: cost of every plane between bins.
            std::vector<float> rightArea(std::size_t(bins), 0.0f);
            std::vector<int> rightCount(std::size_t(bins), 0);
            Box acc;
            int n = 0;
            for (int b = bins - 1; b > 0; --b) {
                acc.grow(binBoxes[std::size_t(b)]);
                n += binCounts[std::size_t(b)];
                rightArea[std::size_t(b)] = acc.area();
                rightCount[std::size_t(b)] = n;
            }
            acc = Box{};
            n = 0;
            for (int b = 0; b < bins - 1; ++b) {
                acc.grow(binBoxes[std::size_t(b)]);
                n += binCounts[std::size_t(b)];
                int right = rightCount[std::size_t(b) + 1];
                if (n == 0 || right == 0) continue;
                float cost = acc.area() * float(n) + rightArea[std::size_t(b) + 1] * float(right);
                if (cost < best.cost) best = {axis, lo + float(b + 1) / scale, cost};
            }
        }
        return best;
    }

    // Fills nodes[index] for order[first, first + count).
    void build(std::size_t index, std::uint32_t first, std::uint32_t count, int level) {
        depth = std::max(depth, level);
        Box bounds, centroidBox;
        for (std::uint32_t i = first; i < first + count; ++i) {
            bounds.grow(boxes[order[i]]);
            centroidBox.grow(centroids[order[i]]);
        }
        nodes[index].min = bounds.lo;
        nodes[index].max = bounds.hi;
        auto makeLeaf = [&] {
            nodes[index].first = std::int32_t(first);
            nodes[index].count = std::int32_t(count);
        };
        if (count <= 1 || level + 1 >= kBvhMaxDepth) return makeLeaf();
        Split split = bestSplit(first, count, centroidBox);
        float leafCost = bounds.area() * float(count);
        float splitCost = options.traversalCost * bounds.area() + split.cost;
        if (split.axis < 0 || (splitCost >= leafCost && count <= std::uint32_t(options.maxLeafTriangles)))
            return makeLeaf();
        auto middle = std::partition(order.begin() + first, order.begin() + first + count, [&](std::uint32_t t) {
            return centroids[t][split.axis] < split.position;
        });
        std::uint32_t leftCount = std::uint32_t(middle - (order.begin() + first));
        if (leftCount == 0 || leftCount == count) return makeLeaf(); // all centroids on one side (rounding)
        std::size_t left = nodes.size();
        nodes.resize(nodes.size() + 2);
        nodes[index].first = std::int32_t(left);
        nodes[index].count = 0;
        build(left, first, leftCount, level + 1);
        build(left + 1, first + leftCount, count - leftCount, level + 1);
    }
};

} // namespace

Bvh buildBvh(const std::vector<glm::vec3>& corners, const BvhBuildOptions& options) {
    Builder b{corners, options, {}, {}, {}, {}, 0};
    std::size_t triangles = corners.size() / 3;
    b.boxes.resize(triangles);
    b.centroids.resize(triangles);
    b.order.resize(triangles);
    for (std::size_t t = 0; t < triangles; ++t) {
        for (int k = 0; k < 3; ++k) b.boxes[t].grow(corners[3 * t + std::size_t(k)]);
        b.centroids[t] = 0.5f * (b.boxes[t].lo + b.boxes[t].hi);
        b.order[t] = std::uint32_t(t);
    }
    Bvh bvh;
    if (triangles == 0) return bvh;
    b.nodes.reserve(2 * triangles);
    b.nodes.resize(1);
    b.build(0, 0, std::uint32_t(triangles), 1);
    bvh.nodes = std::move(b.nodes);
    bvh.triangleOrder = std::move(b.order);
    bvh.depth = b.depth;
    return bvh;
}

float sahCost(const Bvh& bvh, float traversalCost) {
    if (bvh.nodes.empty()) return 0.0f;
    auto area = [](const BvhNode& n) {
        glm::vec3 d = n.max - n.min;
        return 2.0f * (d.x * d.y + d.y * d.z + d.z * d.x);
    };
    float rootArea = area(bvh.nodes[0]);
    double cost = 0.0;
    for (const BvhNode& n : bvh.nodes)
        cost += double(area(n) / rootArea) * (n.count > 0 ? double(n.count) : double(traversalCost));
    return float(cost);
}

} // namespace wrinkle
