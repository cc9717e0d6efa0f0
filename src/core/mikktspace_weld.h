// MikkTSpace's first step (mmikk/MikkTSpace GenerateSharedVerticesIndexList): vertices whose position,
// normal and fed uv are equal float for float are one vertex to it, whatever their indices. Internal to core.
#pragma once

#include "core/mesh.h"

#include <cstdint>
#include <vector>

namespace wrinkle::mikk {

struct Weld {
    // representative[v]: the first vertex with v's attributes (v itself when it has no twin). Empty when no
    // two vertices weld, the usual case: then every vertex is its own representative.
    std::vector<std::uint32_t> representative;
    std::size_t twins = 0; // vertices that are not their own representative

    std::uint32_t of(std::uint32_t v) const { return representative.empty() ? v : representative[v]; }
    bool any() const { return !representative.empty(); }
};

// Equality is float equality (so -0 welds with +0). A vertex with a NaN or an infinity welds with nothing:
// the reference's grid over the bounding box does not define what it does with them.
Weld weldIdenticalVertices(const Mesh& mesh, bool vGrowsUp);

} // namespace wrinkle::mikk
