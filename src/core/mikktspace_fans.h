// The corners around a vertex, in triangle order: MikkTSpace's unit of work (its groups never leave a
// vertex). The test that tells a vertex whose frame is one plain angle-weighted sum, and the corner lists
// the exact path (mikktspace_exact.h) works on. Internal to core.
#pragma once

#include "core/mikktspace_weld.h"

#include <cstdint>
#include <span>
#include <vector>

namespace wrinkle::mikk {

// Larger fans take the exact path.
inline constexpr std::size_t kLargestSimpleFan = 16; // corner numbers fit four bits

// Whether the fan's edges at its vertex pair up one to one (so the reference's greedy pairing has no
// choice to make) into a single chain or ring of triangles: then the reference makes one group of it.
// next[j] / prev[j]: the (welded) vertices after and before the fan's vertex in corner j's triangle.
bool formsOneFan(const std::uint32_t* next, const std::uint32_t* prev, std::size_t k);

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
