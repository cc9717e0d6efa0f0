// The one-fan test and corner lists (mikktspace_fans.h).
#include "core/mikktspace_fans.h"

#include <algorithm>
#include <bit>
#include <cstdint>


namespace wrinkle::mikk {
namespace {

// Each corner's edge to `next` pairs with the corner whose edge comes from there. The reference pairs
// greedily, so where a vertex pair has two candidates on one side the result depends on the order: such a
// fan is refused (two edges to one vertex pointing at one corner, or one edge matching two corners). Then
// every corner has at most one successor and one predecessor, and the fan is one chain or ring when a walk
// from the chain's start (or anywhere on a ring) meets all k corners. Successors are packed four bits each
// into one register, so that the walk does not wait on memory. matches[j]: bit b set where
// prev[b] == next[j].
bool walkOneFan(const std::uint32_t* matches, std::size_t k) {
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

bool formsOneFanScalar(const std::uint32_t* next, const std::uint32_t* prev, std::size_t k) {
    if (k > kLargestSimpleFan) return false;
    std::uint32_t matches[kLargestSimpleFan];
    for (std::size_t j = 0; j < k; ++j) {
        std::uint32_t mask = 0;
        for (std::size_t b = 0; b < k; ++b)
            mask |= std::uint32_t(prev[b] == next[j]) << b;
        matches[j] = mask;
    }
    return walkOneFan(matches, k);
}


} // namespace

bool formsOneFan(const std::uint32_t* next, const std::uint32_t* prev, std::size_t k) {
    return formsOneFanScalar(next, prev, k);
}

CornerLists gatherCornerLists(std::vector<std::pair<std::uint32_t, std::uint32_t>> vertexCorners, const Weld& weld) {
    for (auto& [vertex, corner] : vertexCorners)
        vertex = weld.of(vertex);
    std::sort(vertexCorners.begin(), vertexCorners.end());
    CornerLists lists;
    lists.offsets.push_back(0);
    for (std::size_t i = 0; i < vertexCorners.size(); ++i) {
        if (i == 0 || vertexCorners[i].first != vertexCorners[i - 1].first) {
            if (i != 0) lists.offsets.push_back(std::uint32_t(i));
            lists.vertices.push_back(vertexCorners[i].first);
        }
        lists.corners.push_back(vertexCorners[i].second);
    }
    if (!vertexCorners.empty()) lists.offsets.push_back(std::uint32_t(vertexCorners.size()));
    return lists;
}

} // namespace wrinkle::mikk
