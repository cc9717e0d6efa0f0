// MikkTSpace frames (mikktspace.h): corner counts, the weld, then one SIMD pass over the triangles that
// frames every vertex with one plain group as its last corner arrives (mikktspace_pool.h), and the
// reference's rules for the others (mikktspace_exact.h).
#include "core/mikktspace.h"

#include "core/error.h"
#include "core/mikktspace_exact.h"
#include "core/mikktspace_fans.h"
#include "core/mikktspace_lanes.h"
#include "core/mikktspace_pool.h"
#include "core/mikktspace_scratch.h"
#include "core/mikktspace_triangle.h"
#include "core/mikktspace_weld.h"

#include <algorithm>
#include <string>

namespace wrinkle {
namespace {

using namespace mikk;

void applyExactFrames(Mesh& mesh, ExactFrames& exact) {
    mesh.vertices.insert(mesh.vertices.end(), exact.copies.begin(), exact.copies.end());
    for (const auto& [corner, vertex] : exact.rewrites)
        mesh.indices[corner] = vertex;
}

// The corners of every vertex marked, by a scan of the indices.
void addCornersOf(const Mesh& mesh, const std::vector<std::uint8_t>& marked,
                  std::vector<std::pair<std::uint32_t, std::uint32_t>>& corners) {
    for (std::size_t c = 0; c < mesh.indices.size(); ++c)
        if (marked[mesh.indices[c]] != 0) corners.emplace_back(mesh.indices[c], std::uint32_t(c));
}

// The vertices the pass could not frame, with their corners. Where the weld found twins, those and every
// vertex sharing a triangle with one are framed again: the pass saw a twin as a vertex of its own, and a
// neighbour's fan through a twin as open where the reference sees it closed.
std::vector<std::pair<std::uint32_t, std::uint32_t>> cornersToFrameExactly(const Mesh& mesh, const Weld& weld,
                                                                          PoolResult& pool) {
    if (pool.overflowed.empty() && !weld.any()) return std::move(pool.complexCorners);
    std::vector<std::uint8_t> marked(mesh.vertices.size(), 0);
    for (std::uint32_t v : pool.overflowed)
        marked[v] = 1;
    std::vector<std::pair<std::uint32_t, std::uint32_t>> corners;
    if (!weld.any()) {
        corners = std::move(pool.complexCorners);
        addCornersOf(mesh, marked, corners);
        return corners;
    }
    for (const auto& [vertex, corner] : pool.complexCorners)
        marked[vertex] = 1;
    for (std::size_t t = 0; t < mesh.triangleCount(); ++t) {
        const std::uint32_t* i = &mesh.indices[3 * t];
        if (weld.twinned(i[0]) || weld.twinned(i[1]) || weld.twinned(i[2])) marked[i[0]] = marked[i[1]] = marked[i[2]] = 1;
    }
    addCornersOf(mesh, marked, corners);
    return corners;
}

} // namespace

MikkTSpaceScratch::MikkTSpaceScratch() : buffers_(std::make_unique<Buffers>()) {}
MikkTSpaceScratch::~MikkTSpaceScratch() = default;
MikkTSpaceScratch::MikkTSpaceScratch(MikkTSpaceScratch&&) noexcept = default;
MikkTSpaceScratch& MikkTSpaceScratch::operator=(MikkTSpaceScratch&&) noexcept = default;

MikkTSpaceStats buildMikkTSpaceFrames(Mesh& mesh, const MikkTSpaceOptions& options, MikkTSpaceScratch* scratch) {
    if (mesh.indices.size() % 3 != 0)
        throw Error("mesh has " + std::to_string(mesh.indices.size()) + " indices, not a multiple of 3");
    MikkTSpaceScratch own;
    Buffers& buffers = (scratch != nullptr ? *scratch : own).buffers();
    std::vector<std::uint32_t> unused;
    const std::size_t used = countCorners(mesh, buffers.states, unused); // throws on an index out of range
    MikkTSpaceStats stats;
    if (!mesh.hasUvs) {
        for (Vertex& v : mesh.vertices)
            v.tangent = perpendicularFrame(v.normal);
        mesh.hasTangents = true;
        return stats;
    }
    for (std::uint32_t v : unused)
        mesh.vertices[v].tangent = perpendicularFrame(mesh.vertices[v].normal);
    const bool vGrowsUp = options.uvOrigin == UvOrigin::BottomLeft;
    Welder welder(mesh, vGrowsUp, used, buffers);
    VertexPool pool(mesh, welder, buffers.states, buffers.blocks, options.exactEverywhere);
    std::vector<std::uint8_t> flags =
        sumCorners(mesh, vGrowsUp, pool, options.widestSimd ? CornerLanes::Eight : CornerLanes::Four);
    for (std::uint8_t f : flags) {
        stats.degenerateTriangles += (f & kDegenerate) != 0;
        stats.groupWithAnyTriangles += (f & (kDegenerate | kGroupWithAny)) == kGroupWithAny;
    }
    const Weld weld = welder.finish();
    PoolResult complex = pool.take();
    std::vector<std::pair<std::uint32_t, std::uint32_t>> corners = cornersToFrameExactly(mesh, weld, complex);
    if (!corners.empty()) {
        const CornerLists fans = gatherCornerLists(std::move(corners), weld);
        ExactFrames exact;
        frameExactly({mesh, weld, fans, flags, vGrowsUp}, exact);
        stats.exactVertices = fans.vertices.size();
        stats.splitVertices = exact.copies.size();
        stats.unreachedCorners = exact.unreachedCorners;
        stats.zeroTangents = exact.zeroTangents;
        applyExactFrames(mesh, exact);
    }
    mesh.hasTangents = true;
    return stats;
}

} // namespace wrinkle
