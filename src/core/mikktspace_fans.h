// The corners around a vertex, in triangle order: MikkTSpace's unit of work (its groups never leave a
// vertex). The test that tells a vertex whose frame is one plain angle-weighted sum, and the corner lists
// the exact path (mikktspace_exact.h) works on. Internal to core.
#pragma once

#include "core/mikktspace_weld.h"
#include "core/simd_lanes.h"

#include <bit>
#include <cstdint>
#include <span>
#include <vector>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace wrinkle::mikk {

// Larger fans take the exact path.
inline constexpr std::size_t kLargestSimpleFan = 16; // corner numbers fit four bits

// Each corner's edge to `next` pairs with the corner whose edge comes from there. The reference pairs
// greedily, so where a vertex pair has two candidates on one side the result depends on the order: such a
// fan is refused (two edges to one vertex pointing at one corner, or one edge matching two corners). Then
// every corner has at most one successor and one predecessor, and the fan is one chain or ring when a walk
// from the chain's start (or anywhere on a ring) meets all k corners. Successors are packed four bits each
// into one register, so that the walk does not wait on memory. matches[j]: bit b set where
// prev[b] == next[j].
WRINKLE_LANE_INLINE bool walkOneFan(const std::uint32_t* matches, std::size_t k) {
    std::uint64_t successors = 0;
    std::uint32_t hasSuccessor = 0, hasPredecessor = 0, conflicts = 0;
    for (std::size_t j = 0; j < k; ++j) {
        const std::uint32_t mask = matches[j];
        conflicts |= (mask & (mask - 1)) | (mask & hasPredecessor);
        hasPredecessor |= mask;
        hasSuccessor |= std::uint32_t(mask != 0) << j;
        successors |= std::uint64_t(std::countr_zero(mask | 0x10000u) & 15) << (4 * j);
    }
    const std::uint32_t starts = ((1u << k) - 1u) & ~hasPredecessor;
    if (conflicts != 0 || (starts & (starts - 1)) != 0) return false;
    const unsigned start = starts != 0 ? unsigned(std::countr_zero(starts)) : 0u; // a ring: any corner
    std::size_t visited = 1;
    for (unsigned j = start; (hasSuccessor >> j & 1u) != 0;) {
        j = unsigned(successors >> (4 * j)) & 15u;
        if (j == start) break;
        ++visited;
    }
    return visited == k;
}

// Whether the fan's edges at its vertex pair up one to one (so the reference's greedy pairing has no
// choice to make) into a single chain or ring of triangles: then the reference makes one group of it.
// next[j] / prev[j]: the (welded) vertices after and before the fan's vertex in corner j's triangle.
// Inline: the triangle pass runs it at every vertex, inside its SIMD loop. The comparisons of a fan of up
// to 8 corners go 4 at a time (SSE2, every x86-64 CPU; each register of prev built from scalars, since a
// 16-byte load of values just stored 4 bytes at a time would stall on store forwarding).
WRINKLE_LANE_INLINE bool formsOneFan(const std::uint32_t* next, const std::uint32_t* prev, std::size_t k) {
    if (k > kLargestSimpleFan) return false;
    std::uint32_t matches[kLargestSimpleFan];
#if defined(__SSE2__)
    if (k <= 8) {
        auto at = [&](std::size_t b) { return int(b < k ? prev[b] : 0xffffffffu); }; // no vertex has that
        const __m128i low = _mm_set_epi32(at(3), at(2), at(1), at(0)), high = _mm_set_epi32(at(7), at(6), at(5), at(4));
        for (std::size_t j = 0; j < k; ++j) {
            const __m128i wanted = _mm_set1_epi32(int(next[j]));
            matches[j] = std::uint32_t(_mm_movemask_ps(_mm_castsi128_ps(_mm_cmpeq_epi32(low, wanted)))) |
                         std::uint32_t(_mm_movemask_ps(_mm_castsi128_ps(_mm_cmpeq_epi32(high, wanted)))) << 4;
        }
        return walkOneFan(matches, k);
    }
#endif
    for (std::size_t j = 0; j < k; ++j) {
        std::uint32_t mask = 0;
        for (std::size_t b = 0; b < k; ++b)
            mask |= std::uint32_t(prev[b] == next[j]) << b;
        matches[j] = mask;
    }
    return walkOneFan(matches, k);
}

// Corner lists per welded vertex, in ascending corner order (corner c is corner c % 3 of triangle c / 3).
struct CornerLists {
    std::vector<std::uint32_t> vertices; // welded representatives
    std::vector<std::uint32_t> offsets;  // vertices.size() + 1
    std::vector<std::uint32_t> corners;

    std::span<const std::uint32_t> of(std::size_t i) const {
        return {corners.data() + offsets[i], corners.data() + offsets[i + 1]};
    }
};

// Builds the lists from (vertex, corner) pairs of any order: vertices become their representatives, so a
// vertex's twins share its list.
CornerLists gatherCornerLists(std::vector<std::pair<std::uint32_t, std::uint32_t>> vertexCorners, const Weld& weld);

} // namespace wrinkle::mikk
