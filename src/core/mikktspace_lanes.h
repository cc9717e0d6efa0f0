// The SIMD triangle pass of buildMikkTSpaceFrames (mikktspace.h), W triangles at a time: the reference's
// flags per triangle, bit for bit, and each corner's contribution to its vertex's angle-weighted sums.
// Internal to core.
#pragma once

#include "core/corner_accumulation.h"
#include "core/mesh.h"
#include "core/mikktspace_pool.h"
#include "core/simd_lanes.h"

#include <cstdint>
#include <vector>

namespace wrinkle::mikk {

// Every triangle's flags (mikktspace_triangle.h), and each corner's contribution to its vertex's sums
// added into `pool` (which frames each vertex at its last corner; the sums are VertexBlock's).
std::vector<std::uint8_t> sumCorners(const Mesh& mesh, bool vGrowsUp, VertexPool& pool,
                                     CornerLanes lanes = CornerLanes::Eight);

// Some unit tangent perpendicular to the normal, w = +1: for vertices nothing gives a frame.
glm::vec4 perpendicularFrame(glm::vec3 normal);

} // namespace wrinkle::mikk
