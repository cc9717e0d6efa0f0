// The triangle pass of buildTangentFrames (tangent_frames.h): every triangle's unit dP/du, weighted by the
// corner angle, added to each corner's vertex in the sum of that corner's handedness. Internal to core.
#pragma once

#include "core/mesh.h"
#include "core/zeroed_array.h"

#include <cstddef>
#include <cstdint>

namespace wrinkle {

// Per vertex and handedness: xyz, the angle-weighted sum of the unit T of its corners; w, how many corners
// (so a vertex "received" a handedness iff w > 0, whatever the sum came to). 16 bytes, one SIMD add.
using CornerSum = glm::vec4;

struct CornerSums {
    ZeroedArray<CornerSum> rightHanded;    // per vertex, w = +1 corners
    ZeroedArray<CornerSum> leftHanded;     // per vertex, w = -1 corners; empty until the first one
    ZeroedArray<std::uint8_t> leftCorners; // per triangle: bit k set when corner k has w = -1
    std::size_t degenerateTriangles = 0;
};

// How many triangles at a time: Eight with AVX2 where the CPU has it (else 4), Four the path every other
// CPU takes. Both give the same bits.
enum class CornerLanes { Eight, Four };

// Handedness per corner: w = sign(dot(cross(N, T), bitangent)), bitangent = -dP/dv, or +dP/dv when
// vGrowsUp. Reads the mesh only; throws Error on an index out of range.
CornerSums accumulateCorners(const Mesh& mesh, bool vGrowsUp, CornerLanes lanes = CornerLanes::Eight);

} // namespace wrinkle
