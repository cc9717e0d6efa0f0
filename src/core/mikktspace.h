// MikkTSpace tangent frames (Mikkelsen 2008, "Simulation of Wrinkled Surfaces Revisited"; the reference
// implementation is mmikk/MikkTSpace, genTangSpaceDefault): the contract glTF's normal maps are baked
// against (glTF 2.0 §3.7.2.1), reproduced corner for corner (DESIGN.md "MikkTSpace is the contract for
// glTF"). Per triangle the lecture's T = dP/du from UVW^-1 x TriM (tangent_space.h); per vertex, the
// triangles grouped by shared edges and uv orientation, each one's unit T projected into the plane of N
// and weighted by its corner angle there; a vertex gets one frame per group, so it is split where the
// reference gives it several (mirrored uvs, fans of separate triangles, normals against the winding).
#pragma once

#include "core/mesh.h"
#include "core/tangent_frames.h"

#include <cstddef>
#include <memory>

namespace wrinkle {

namespace mikk {
struct Buffers;
}

// The buffers of a build, to keep across the builds of many meshes (a file's primitives, a benchmark's
// iterations): a build then touches memory the process already has instead of fresh pages, whose first
// touch the kernel charges a fault each.
class MikkTSpaceScratch {
  public:
    MikkTSpaceScratch();
    ~MikkTSpaceScratch();
    MikkTSpaceScratch(MikkTSpaceScratch&&) noexcept;
    MikkTSpaceScratch& operator=(MikkTSpaceScratch&&) noexcept;
    mikk::Buffers& buffers() { return *buffers_; }

  private:
    std::unique_ptr<mikk::Buffers> buffers_;
};

struct MikkTSpaceOptions {
    // TopLeft (glTF, Vulkan): the reference is fed (u, 1 - v) and its sign kept, as Blender's glTF
    // exporter does; BottomLeft: (u, v).
    UvOrigin uvOrigin = UvOrigin::TopLeft;
    // false: 4 SIMD lanes, the path every CPU has, instead of 8 where the CPU has AVX2 (same bits).
    bool widestSimd = true;
    // true: every vertex through the scalar reference rules, none through the SIMD sum (tests compare them).
    bool exactEverywhere = false;
};

struct MikkTSpaceStats {
    std::size_t splitVertices = 0;         // copies appended for vertices with several frames
    std::size_t exactVertices = 0;         // vertices framed by the scalar reference rules
    std::size_t degenerateTriangles = 0;   // two corners at one position: frames copied onto them
    std::size_t groupWithAnyTriangles = 0; // zero uv area (or a zero derivative): no part in any sum
    std::size_t unreachedCorners = 0;      // corners no group reached: the reference's (1, 0, 0), w = -1
    std::size_t zeroTangents = 0;          // frames whose sum came to nothing: zero tangent, as the reference
};

// Writes vertex.tangent = vec4(T, w) for every vertex and sets mesh.hasTangents; appends a copy for each
// further frame a vertex gets and points those corners at it (triangle and corner order kept). A vertex
// no triangle uses gets some unit tangent perpendicular to N. Throws Error when the index count is not a
// multiple of 3 or an index is out of range (mesh unchanged). Normals must be unit length (as the
// reference assumes). A mesh without uvs (hasUvs false) gets some unit tangent perpendicular to N, w = +1,
// at every vertex: nothing defines one.
// `scratch`: buffers to reuse (none: the build allocates its own).
MikkTSpaceStats buildMikkTSpaceFrames(Mesh& mesh, const MikkTSpaceOptions& options = {},
                                      MikkTSpaceScratch* scratch = nullptr);

} // namespace wrinkle
