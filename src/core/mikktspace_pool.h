// Per-vertex state of the MikkTSpace builder's triangle pass: a vertex gets a block from a small pool at
// its first corner (and its key goes to the weld), collects its corners' sums and corner ids there, and is
// framed (or handed to the exact path) the moment its last corner arrives, when the block goes back to the
// pool. A vertex the weld later finds twinned is framed again by the exact path. On a mesh whose triangle
// order is coherent (any exported or optimised one) only a thin front of vertices is open at a time, so
// the blocks stay in cache: the pass costs no more memory traffic than reading the mesh once. Internal to
// core.
#pragma once

#include "core/mesh.h"
#include "core/mikktspace_fans.h"
#include "core/mikktspace_weld.h"
#include "core/simd_lanes.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <utility>
#include <vector>

namespace wrinkle::mikk {

// Per vertex: corners not yet seen (counted by a first pass over the indices), and its open block + 1.
struct VertexState {
    std::uint32_t remaining = 0;
    std::uint32_t block = 0;
};

// Counts each vertex's corners into `states` (resized to the vertex count); returns how many vertices have
// some and appends those that have none to `unused`. Throws Error on an index out of range.
std::size_t countCorners(const Mesh& mesh, std::vector<VertexState>& states, std::vector<std::uint32_t>& unused);

// Seen bits of a block: which orientations and whether an unusable triangle (degenerate, group with any).
enum Seen : std::uint8_t { kSeenPreserving = 1, kSeenReversing = 2, kSeenUnusable = 4 };

// With theta a corner's angle between its edges projected into the plane of N, u and v its triangle's
// unit dP/du and dP/dv' turned by the triangle's orientation and projected into that plane, u normalised,
// and phi the angle from u to v there:
struct alignas(64) VertexBlock {
    lanes::Float4 weighted; // (sum theta u, sum theta * (+1 orientation preserving, else -1))
    lanes::Float4 unit;     // (sum u, sum sin phi; NaN if a corner was unsure)
    std::uint8_t count, seen;
    // Per corner, in arrival (triangle) order, for the first 13: its id, and the vertices after and before
    // this one in its triangle (kept here so that the fan test reads no index).
    std::uint32_t corners[13];
    std::uint32_t next[13], prev[13];
};
static_assert(sizeof(VertexBlock) == 192, "three cache lines");
inline constexpr std::size_t kBlockCorners = 13;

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
inline constexpr float kOppositeMargin = 0.02f;
// And the frame is the sum's direction: where the weighted sum is long next to its weights, an error e in
// the contributions turns it by at most e / 0.25 (1e-5 here), far below the 0.01 deg the frames must meet;
// a shorter one (contributions that nearly cancel) is left to the reference's own arithmetic.
inline constexpr float kShortestSum = 0.25f;
// The reference's corner angle is acos of a float dot product of unit vectors, which rounds to exactly 0
// below about 4e-4 rad: a vertex whose angles sum to less than this may get its zero tangent.
inline constexpr float kSmallestWeight = 4e-3f;
inline constexpr float kHalfPiSquared = 0.5f * 3.14159265f * 3.14159265f;

WRINKLE_LANE_INLINE float lengthSquared3(const lanes::Float4& v) { return v[0] * v[0] + v[1] * v[1] + v[2] * v[2]; }

WRINKLE_LANE_INLINE bool oneSubgroup(const VertexBlock& b, float sumLengthSquared) {
    const float weight = std::abs(b.weighted[3]);
    if (!(sumLengthSquared > kShortestSum * kShortestSum * weight * weight && weight > kSmallestWeight)) return false;
    if (b.count == 1) return b.unit[3] == b.unit[3]; // not NaN
    const float k = float(b.count), unitSum2 = lengthSquared3(b.unit);
    const float spread = std::max(0.0f, (k * k - unitSum2) / (2.0f * k - 1.0f));
    const float slack = 2.0f * (1.0f - (k - std::abs(b.unit[3]))) - kOppositeMargin; // 2 s - margin
    return unitSum2 >= (k - 1.0f) * (k - 1.0f) && slack >= 0.0f && slack * slack >= kHalfPiSquared * spread;
}

struct PoolResult {
    std::vector<std::pair<std::uint32_t, std::uint32_t>> complexCorners; // (vertex, corner) for the exact path
    std::vector<std::uint32_t> overflowed; // complex vertices with more corners than a block holds
};

class VertexPool {
  public:
    // everyVertexExact: hand every vertex to the exact path (tests compare both paths).
    // blocks: storage kept between builds (emptied here).
    // welder: gets every vertex once, when its first corner arrives.
    VertexPool(Mesh& mesh, Welder& welder, std::vector<VertexState>& states, std::vector<VertexBlock>& blocks,
               bool everyVertexExact)
        : mesh_(mesh), welder_(welder), states_(states.data()), storage_(blocks), everyVertexExact_(everyVertexExact) {
        storage_.clear();
        blocks_ = storage_.data();
    }

    // One corner's contribution. A vertex's first corner opens its block; its last queues it for flush().
    WRINKLE_LANE_INLINE void add(std::uint32_t vertex, std::uint32_t corner, std::uint32_t next, std::uint32_t prev,
                                 std::uint8_t seen, const lanes::Float4& weighted, const lanes::Float4& unit) {
        VertexState& state = states_[vertex];
        if (state.block == 0) state.block = open(vertex);
        VertexBlock& b = blocks_[state.block - 1];
        b.weighted += weighted;
        b.unit += unit;
        const std::size_t slot = b.count < kBlockCorners ? b.count : kBlockCorners - 1; // past it: overflowed
        b.corners[slot] = corner, b.next[slot] = next, b.prev[slot] = prev;
        b.count = std::uint8_t(b.count + (b.count != 255));
        b.seen |= seen;
        if (--state.remaining == 0) closing_[closingCount_++] = vertex;
    }

    // Welds the vertices opened and frames those completed since the last flush. Called once per group of
    // triangles (at most kPending corners), inlined into the SIMD loop of each width: a call out of AVX2
    // code into baseline code at every vertex cost more than the framing.
    WRINKLE_LANE_INLINE void flush() {
        for (std::size_t i = 0; i < openedCount_; ++i)
            welder_.add(opened_[i]);
        for (std::size_t i = 0; i < closingCount_; ++i)
            close(closing_[i]);
        openedCount_ = closingCount_ = 0;
    }
    static constexpr std::size_t kPending = 24;

    PoolResult take() { return std::move(result_); }

  private:
    WRINKLE_LANE_INLINE std::uint32_t open(std::uint32_t vertex) {
        opened_[openedCount_++] = vertex;
        if (freeHead_ == 0) return grow();
        const std::uint32_t block = freeHead_;
        VertexBlock& b = blocks_[block - 1];
        freeHead_ = b.corners[0];
        b.weighted = lanes::Float4{};
        b.unit = lanes::Float4{};
        b.count = 0, b.seen = 0;
        return block;
    }
    std::uint32_t grow();

    // A vertex is framed here when its corners are all usable, of one orientation, form one fan (so the
    // reference makes one group of them) and its sums prove one subgroup; any other goes to the exact
    // path with its corner ids.
    WRINKLE_LANE_INLINE void close(std::uint32_t vertex) {
        VertexState& state = states_[vertex];
        const VertexBlock& b = blocks_[state.block - 1];
        const float lengthSquared = lengthSquared3(b.weighted);
        const bool framed = !everyVertexExact_ && (b.seen & kSeenUnusable) == 0 &&
                            (b.seen & (kSeenPreserving | kSeenReversing)) != (kSeenPreserving | kSeenReversing) &&
                            b.count <= kBlockCorners && oneSubgroup(b, lengthSquared) &&
                            (b.count == 1 || formsOneFan(b.next, b.prev, b.count));
        if (framed) {
            const float inverse = 1.0f / std::sqrt(lengthSquared); // exactly unit: consumers take dot products
            mesh_.vertices[vertex].tangent = glm::vec4(b.weighted[0] * inverse, b.weighted[1] * inverse,
                                                       b.weighted[2] * inverse, b.weighted[3] > 0.0f ? 1.0f : -1.0f);
        } else {
            handOver(vertex, b);
        }
        blocks_[state.block - 1].corners[0] = freeHead_; // b is done with
        freeHead_ = state.block;
        state.block = 0;
    }
    void handOver(std::uint32_t vertex, const VertexBlock& b); // to the exact path

    Mesh& mesh_;
    Welder& welder_;
    // Raw pointers: reached through the vectors, every store (of a float vector, which may alias anything)
    // made the compiler reload them.
    VertexState* states_;
    std::vector<VertexBlock>& storage_;
    VertexBlock* blocks_;         // storage_.data(), refreshed when it grows
    std::uint32_t freeHead_ = 0;  // block + 1 of the first free block; free blocks chain through corners[0]
    bool everyVertexExact_;
    std::uint32_t opened_[kPending], closing_[kPending];
    std::size_t openedCount_ = 0, closingCount_ = 0;
    PoolResult result_;
};

} // namespace wrinkle::mikk
