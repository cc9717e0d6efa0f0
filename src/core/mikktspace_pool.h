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

struct PoolResult {
    std::vector<std::pair<std::uint32_t, std::uint32_t>> complexCorners; // (vertex, corner) for the exact path
    std::vector<std::uint32_t> overflowed; // complex vertices with more corners than a block holds
};

class VertexPool {
  public:
    // everyVertexExact: hand every vertex to the exact path (tests compare both paths).
    // blocks, freeBlocks: storage kept between builds (emptied here).
    // welder: gets every vertex once, when its first corner arrives.
    VertexPool(Mesh& mesh, Welder& welder, std::vector<VertexState>& states, std::vector<VertexBlock>& blocks,
               std::vector<std::uint32_t>& freeBlocks, bool everyVertexExact)
        : mesh_(mesh), welder_(welder), states_(states), blocks_(blocks), free_(freeBlocks),
          everyVertexExact_(everyVertexExact) {
        blocks_.clear();
        free_.clear();
    }

    // One corner's contribution. A vertex's first corner opens its block; its last queues it for flush().
    WRINKLE_LANE_INLINE void add(std::uint32_t vertex, std::uint32_t corner, std::uint32_t next, std::uint32_t prev,
                                 std::uint8_t seen, const lanes::Float4& weighted, const lanes::Float4& unit) {
        VertexState& state = states_[vertex];
        if (state.block == 0) state.block = open(vertex);
        VertexBlock& b = blocks_[state.block - 1];
        b.weighted += weighted;
        b.unit += unit;
        if (b.count < kBlockCorners) b.corners[b.count] = corner, b.next[b.count] = next, b.prev[b.count] = prev;
        b.count = std::uint8_t(b.count + (b.count != 255));
        b.seen |= seen;
        if (--state.remaining == 0) closing_[closingCount_++] = vertex;
    }

    // Welds the vertices opened and frames those completed since the last flush. Called once per group of
    // triangles (at most kPending corners): out of the SIMD loop, so that its scalar code does not break it
    // at every vertex.
    void flush();
    static constexpr std::size_t kPending = 24;

    PoolResult take() { return std::move(result_); }

  private:
    WRINKLE_LANE_INLINE std::uint32_t open(std::uint32_t vertex) {
        opened_[openedCount_++] = vertex;
        if (free_.empty()) return grow();
        const std::uint32_t block = free_.back();
        free_.pop_back();
        VertexBlock& b = blocks_[block - 1];
        b.weighted = lanes::Float4{};
        b.unit = lanes::Float4{};
        b.count = 0, b.seen = 0;
        return block;
    }
    std::uint32_t grow();
    void close(std::uint32_t vertex);

    Mesh& mesh_;
    Welder& welder_;
    std::vector<VertexState>& states_;
    std::vector<VertexBlock>& blocks_;
    std::vector<std::uint32_t>& free_; // block indices + 1
    bool everyVertexExact_;
    std::uint32_t opened_[kPending], closing_[kPending];
    std::size_t openedCount_ = 0, closingCount_ = 0;
    PoolResult result_;
};

} // namespace wrinkle::mikk
