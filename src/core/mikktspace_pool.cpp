// The vertex pool of the MikkTSpace triangle pass (mikktspace_pool.h): corner counts, blocks, and the
// framing of a vertex once all its corners are in.
#include "core/mikktspace_pool.h"

#include "core/error.h"
#include "core/mikktspace_fans.h"

#include <algorithm>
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
//  - Bitangents: v is u turned by phi in the plane. If every |sin phi| >= s with one sign, phi lies within
//    [asin s, pi - asin s] (or its negative), so two bitangents differ by at most a + pi - 2 asin s <=
//    a + pi - 2 s; and s = 1 - (k - |sum sin phi|) bounds the smallest |sin phi| (and, > 0, proves one sign).
// Both pairs stay 0.02 rad from opposite when 2 s - 0.02 >= pi sqrt(e/2). Without square roots (their
// latency was most of a vertex's framing): with |sum u| >= k - 1, e = (k^2 - |sum u|^2) / (k + |sum u|)
// <= (k^2 - |sum u|^2) / (2k - 1). A lone corner has no pair.
constexpr float kOppositeMargin = 0.02f;
// And the frame is the sum's direction: where the weighted sum is long next to its weights, an error e in
// the contributions turns it by at most e / 0.25 (1e-5 here), far below the 0.01 deg the frames must meet;
// a shorter one (contributions that nearly cancel) is left to the reference's own arithmetic.
constexpr float kShortestSum = 0.25f;
// The reference's corner angle is acos of a float dot product of unit vectors, which rounds to exactly 0
// below about 4e-4 rad: a vertex whose angles sum to less than this may get its zero tangent.
constexpr float kSmallestWeight = 4e-3f;
constexpr float kHalfPiSquared = 0.5f * 3.14159265f * 3.14159265f;

float lengthSquared3(const lanes::Float4& v) { return v[0] * v[0] + v[1] * v[1] + v[2] * v[2]; }

bool oneSubgroup(const VertexBlock& b, float sumLengthSquared) {
    const float weight = std::abs(b.weighted[3]);
    if (!(sumLengthSquared > kShortestSum * kShortestSum * weight * weight && weight > kSmallestWeight)) return false;
    if (b.count == 1) return b.unit[3] == b.unit[3]; // not NaN
    const float k = float(b.count), unitSum2 = lengthSquared3(b.unit);
    const float spread = std::max(0.0f, (k * k - unitSum2) / (2.0f * k - 1.0f));
    const float slack = 2.0f * (1.0f - (k - std::abs(b.unit[3]))) - kOppositeMargin; // 2 s - margin
    return unitSum2 >= (k - 1.0f) * (k - 1.0f) && slack >= 0.0f && slack * slack >= kHalfPiSquared * spread;
}

} // namespace

// Four streams over four quarters of the indices: neighbouring corners mostly share vertices, so a
// single stream's increments wait on each other through memory (measured 14 ms for 6M corners, one
// stream; four break the chains).
std::size_t countCorners(const Mesh& mesh, std::vector<VertexState>& states, std::vector<std::uint32_t>& unused) {
    states.assign(mesh.vertices.size(), VertexState{});
    const std::size_t n = mesh.vertices.size(), count = mesh.indices.size(), quarter = count / 4;
    const std::uint32_t* indices = mesh.indices.data();
    std::uint32_t largest = 0;
    for (std::size_t i = 0; i < quarter; ++i) {
        const std::uint32_t a = indices[i], b = indices[quarter + i], c = indices[2 * quarter + i], d = indices[3 * quarter + i];
        largest = std::max(largest, std::max(std::max(a, b), std::max(c, d)));
        if (largest >= n) break;
        ++states[a].remaining, ++states[b].remaining, ++states[c].remaining, ++states[d].remaining;
    }
    for (std::size_t i = 4 * quarter; i < count && largest < n; ++i) {
        largest = std::max(largest, indices[i]);
        if (largest < n) ++states[indices[i]].remaining;
    }
    if (count != 0 && largest >= n) {
        states.clear();
        throw Error("mesh index " + std::to_string(largest) + " is out of range (" + std::to_string(n) + " vertices)");
    }
    for (std::size_t v = 0; v < n; ++v)
        if (states[v].remaining == 0) unused.push_back(std::uint32_t(v));
    return n - unused.size();
}

std::uint32_t VertexPool::grow() {
    blocks_.emplace_back();
    std::memset(&blocks_.back(), 0, sizeof(VertexBlock));
    return std::uint32_t(blocks_.size());
}

void VertexPool::flush() {
    for (std::size_t i = 0; i < openedCount_; ++i)
        welder_.add(opened_[i]);
    for (std::size_t i = 0; i < closingCount_; ++i)
        close(closing_[i]);
    openedCount_ = closingCount_ = 0;
}

// A vertex is framed here when its corners are all usable, of one orientation, not welded with another
// vertex, form one fan (so the reference makes one group of them) and its sums prove one subgroup; any
// other goes to the exact path with its corner ids.
// A vertex is framed here when its corners are all usable, of one orientation, form one fan (so the
// reference makes one group of them) and its sums prove one subgroup; any other goes to the exact path
// with its corner ids.
void VertexPool::close(std::uint32_t vertex) {
    VertexState& state = states_[vertex];
    const VertexBlock& b = blocks_[state.block - 1];
    bool framed = !everyVertexExact_ && (b.seen & kSeenUnusable) == 0 &&
                  (b.seen & (kSeenPreserving | kSeenReversing)) != (kSeenPreserving | kSeenReversing) &&
                  b.count <= kBlockCorners;
    const float lengthSquared = lengthSquared3(b.weighted);
    framed = framed && oneSubgroup(b, lengthSquared);
    framed = framed && (b.count == 1 || formsOneFan(b.next, b.prev, b.count));
    if (framed) {
        const float inverse = 1.0f / std::sqrt(lengthSquared); // exactly unit: consumers take dot products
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
