// The vertex pool of the MikkTSpace triangle pass (mikktspace_pool.h): corner counts, blocks, and the
// framing of a vertex once all its corners are in.
#include "core/mikktspace_pool.h"

#include "core/error.h"
#include "core/mikktspace_fans.h"

#include <cmath>
#include <string>

namespace wrinkle::mikk {
namespace {

// Why one plain sum is the reference's frame. The reference splits a group into subgroups where two
// members' projected unit tangents or bitangents have a float cosine of -1 or less; we prove no pair comes
// within 1.1 deg of opposite (1 + cos > 2e-4, far beyond what our approximations, 1e-5, and the
// reference's rounding, 1e-7, could bring down to -1).
//  - Tangents: for k unit vectors with |sum u| = k - e, two of them at an angle a give
//    |sum u| <= k - 2 + 2 cos(a/2), so a <= 2 acos(1 - e/2) <= pi sqrt(e/2).
//  - Bitangents: v is u turned by phi in the plane (one orientation: phi of one sign). If every
//    sin phi >= s, phi lies within [asin s, pi - asin s], so two bitangents differ by at most
//    a + pi - 2 asin s <= a + pi - 2 s; and s = 1 - (k - sum sin phi) bounds the smallest sin phi.
// Both pairs stay 0.02 rad from opposite when 2 s - pi sqrt(e/2) >= 0.02. A lone corner has no pair.
constexpr float kOppositeMargin = 0.02f;
// And the frame is the sum's direction: where the weighted sum is long next to its weights, an error e in
// the contributions turns it by at most e / 0.25 (1e-5 here), far below the 0.01 deg the frames must meet;
// a shorter one (contributions that nearly cancel) is left to the reference's own arithmetic.
constexpr float kShortestSum = 0.25f;
constexpr float kPi = 3.14159265f;

float lengthSquared3(const lanes::Float4& v) { return v[0] * v[0] + v[1] * v[1] + v[2] * v[2]; }

bool oneSubgroup(const VertexBlock& b, float sumLengthSquared) {
    const float weight = std::abs(b.weighted[3]);
    if (!(sumLengthSquared > kShortestSum * kShortestSum * weight * weight && sumLengthSquared > 0.0f)) return false;
    if (b.count == 1) return b.unit[3] == b.unit[3]; // not NaN
    const float k = float(b.count);
    const float spread = std::max(0.0f, k - std::sqrt(lengthSquared3(b.unit)));
    const float smallestSine = 1.0f - (k - b.unit[3]);
    return 2.0f * smallestSine - kPi * std::sqrt(0.5f * spread) >= kOppositeMargin; // false for NaN
}

constexpr std::uint32_t kNext[3] = {1, 2, 0}, kPrev[3] = {2, 0, 1};

} // namespace

std::size_t countCorners(const Mesh& mesh, std::vector<VertexState>& states, std::vector<std::uint32_t>& unused) {
    states.assign(mesh.vertices.size(), VertexState{});
    const std::size_t n = mesh.vertices.size();
    for (std::uint32_t index : mesh.indices) {
        if (index >= n)
            throw Error("mesh index " + std::to_string(index) + " is out of range (" + std::to_string(n) +
                        " vertices)");
        ++states[index].remaining;
    }
    for (std::size_t v = 0; v < n; ++v)
        if (states[v].remaining == 0) unused.push_back(std::uint32_t(v));
    return n - unused.size();
}

std::uint32_t VertexPool::open(std::uint32_t vertex) {
    welder_.add(vertex);
    if (free_.empty()) {
        blocks_.emplace_back();
        std::memset(&blocks_.back(), 0, sizeof(VertexBlock));
        return std::uint32_t(blocks_.size());
    }
    const std::uint32_t block = free_.back();
    free_.pop_back();
    std::memset(&blocks_[block - 1], 0, offsetof(VertexBlock, corners));
    return block;
}

// A vertex is framed here when its corners are all usable, of one orientation, not welded with another
// vertex, form one fan (so the reference makes one group of them) and its sums prove one subgroup; any
// other goes to the exact path with its corner ids.
// A vertex is framed here when its corners are all usable, of one orientation, form one fan (so the
// reference makes one group of them) and its sums prove one subgroup; any other goes to the exact path
// with its corner ids.
void VertexPool::close(std::uint32_t vertex, VertexState& state) {
    const VertexBlock& b = blocks_[state.block - 1];
    bool framed = !everyVertexExact_ && (b.seen & kSeenUnusable) == 0 &&
                  (b.seen & (kSeenPreserving | kSeenReversing)) != (kSeenPreserving | kSeenReversing) &&
                  b.count <= kLargestSimpleFan;
    const float lengthSquared = lengthSquared3(b.weighted);
    framed = framed && oneSubgroup(b, lengthSquared);
    if (framed && b.count > 1) {
        std::uint32_t next[kLargestSimpleFan], prev[kLargestSimpleFan];
        const std::uint32_t* indices = mesh_.indices.data();
        for (std::size_t j = 0; j < b.count; ++j) {
            const std::uint32_t c = b.corners[j], k = c % 3, base = c - k;
            next[j] = indices[base + kNext[k]];
            prev[j] = indices[base + kPrev[k]];
        }
        framed = formsOneFan(next, prev, b.count);
    }
    if (framed) {
        const float inverse = 1.0f / std::sqrt(lengthSquared);
        mesh_.vertices[vertex].tangent = glm::vec4(b.weighted[0] * inverse, b.weighted[1] * inverse,
                                                   b.weighted[2] * inverse, b.weighted[3] > 0.0f ? 1.0f : -1.0f);
    } else if (b.count > kBlockCorners) {
        result_.overflowed.push_back(vertex);
    } else {
        for (std::size_t j = 0; j < b.count; ++j)
            result_.complexCorners.emplace_back(vertex, b.corners[j]);
    }
    free_.push_back(state.block);
    state.block = 0;
}

} // namespace wrinkle::mikk
