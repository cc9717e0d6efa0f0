// The buffers of one MikkTSpace build (mikktspace.h's MikkTSpaceScratch), kept between builds so that a
// build touches memory the process already has. Internal to core.
#pragma once

#include "core/mikktspace_pool.h"

#include <cstdint>
#include <vector>

namespace wrinkle::mikk {

struct Buffers {
    std::vector<VertexState> states;   // per vertex (mikktspace_pool.h)
    std::vector<std::uint64_t> weldEntries; // the weld's buckets (mikktspace_weld.cpp) ...
    std::vector<std::uint32_t> weldFill;    // ... how full each is
    std::vector<std::uint16_t> weldTable;   // ... and the table one bucket is welded in
    std::vector<VertexBlock> blocks;   // the pool's blocks
};

} // namespace wrinkle::mikk
