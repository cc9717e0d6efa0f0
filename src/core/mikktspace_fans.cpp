// The one-fan test and corner lists (mikktspace_fans.h).
#include "core/mikktspace_fans.h"

#include <algorithm>
#include <bit>
#include <cstdint>


namespace wrinkle::mikk {
namespace {

// Corners up to 8, branch free: fixed trip counts and a walk of eight steps (a fan's size varies from
// vertex to vertex, and the loops' exits mispredicted at every vertex).
bool formsOneSmallFan(const std::uint32_t* next, const std::uint32_t* prev, std::size_t k) {
    std::uint32_t p[8], n[8];
    for (std::size_t b = 0; b < 8; ++b) {
        p[b] = b < k ? prev[b] : 0xffffffffu; // values no vertex has, and that differ
        n[b] = b < k ? next[b] : 0xfffffffeu;
    }
    std::uint64_t successors = 0;
    std::uint32_t predecessors = 0, hasSuccessor = 0, conflicts = 0;
    for (std::size_t j = 0; j < 8; ++j) {
        std::uint32_t mask = 0;
        for (std::size_t b = 0; b < 8; ++b)
            mask |= std::uint32_t(p[b] == n[j]) << b;
        conflicts |= (mask & (mask - 1)) | (mask & predecessors);
        predecessors |= mask;
        hasSuccessor |= std::uint32_t(mask != 0) << j;
        successors |= std::uint64_t(std::countr_zero(mask | 0x100u) & 15) << (4 * j);
    }
    const std::uint32_t all = (1u << k) - 1u, starts = all & ~predecessors;
    const unsigned start = unsigned(std::countr_zero(starts | 0x100u)) & 7u; // a ring: corner 0
    std::uint32_t visited = 1u << start;
    unsigned j = start;
    for (int step = 0; step < 7; ++step) { // stays put once the chain ends
        const unsigned following = unsigned(successors >> (4 * j)) & 15u;
        j = (hasSuccessor >> j & 1u) != 0 ? following : j;
        visited |= 1u << j;
    }
    return conflicts == 0 && (starts & (starts - 1)) == 0 && visited == all;
}

} // namespace

// Each corner's edge to `next` pairs with the corner whose edge comes from there. The reference pairs
// greedily, so where a vertex pair has two candidates on one side the result depends on the order: such a
// fan is refused (two edges to one vertex pointing at one corner, or one edge matching two corners). Then
// every corner has at most one successor and one predecessor, and the fan is one chain or ring when a walk
// from the chain's start (or anywhere on a ring) meets all k corners. Successors are packed four bits each
// into one register, so the walk does not wait on memory.
bool formsOneFan(const std::uint32_t* next, const std::uint32_t* prev, std::size_t k) {
    if (k <= 8) return formsOneSmallFan(next, prev, k);
    if (k > kLargestSimpleFan) return false;
    std::uint64_t successors = 0;
    std::uint32_t hasSuccessor = 0, hasPredecessor = 0;
    for (std::size_t j = 0; j < k; ++j) {
        std::uint32_t mask = 0;
        for (std::size_t b = 0; b < k; ++b)
            mask |= std::uint32_t(prev[b] == next[j]) << b;
        if ((mask & (mask - 1)) != 0 || (mask & hasPredecessor) != 0) return false;
        hasPredecessor |= mask;
        if (mask == 0) continue;
        hasSuccessor |= 1u << j;
        successors |= std::uint64_t(std::countr_zero(mask)) << (4 * j);
    }
    const std::uint32_t starts = ((1u << k) - 1u) & ~hasPredecessor;
    if ((starts & (starts - 1)) != 0) return false;
    const unsigned start = starts != 0 ? unsigned(std::countr_zero(starts)) : 0u;
    std::size_t visited = 1;
    for (unsigned j = start; (hasSuccessor >> j & 1u) != 0;) {
        j = unsigned(successors >> (4 * j)) & 15u;
        if (j == start) break;
        ++visited;
    }
    return visited == k;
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
