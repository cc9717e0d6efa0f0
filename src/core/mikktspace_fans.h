// The corners around each vertex, in triangle order (MikkTSpace's unit of work: its groups never leave a
// vertex), and the test that tells the vertices whose frame is one plain angle-weighted sum from those that
// need the reference's full rules. Internal to core.
#pragma once

#include "core/mesh.h"
#include "core/mikktspace_weld.h"

#include <cstdint>
#include <span>
#include <vector>

namespace wrinkle::mikk {

// Corner c is corner c % 3 of triangle c / 3.
struct Fans {
    std::vector<std::uint32_t> offsets; // per welded vertex v: its corners are corners[offsets[v], offsets[v + 1])
    std::vector<std::uint32_t> corners; // ascending within each vertex

    std::span<const std::uint32_t> of(std::uint32_t v) const {
        return {corners.data() + offsets[v], corners.data() + offsets[v + 1]};
    }
};

// Every corner under its vertex's representative (a welded twin's corners join its representative's fan).
Fans gatherFans(const Mesh& mesh, const Weld& weld);

enum class VertexKind : std::uint8_t {
    Unused,  // no corner: nothing defines a frame
    Twin,    // welded into another vertex: handled with its representative
    Simple,  // one group: every corner good, one orientation, edges paired one to one into one fan
    Complex, // anything else: the reference's rules vertex by vertex
};

// Per vertex. triangleFlags: mikktspace_triangle.h's flags per triangle.
std::vector<VertexKind> classifyVertices(const Mesh& mesh, const Weld& weld, const Fans& fans,
                                         std::span<const std::uint8_t> triangleFlags);

} // namespace wrinkle::mikk
