// Fans and the simple-vertex test (mikktspace_fans.h). A vertex is simple when the reference would give
// it exactly one group: all its triangles usable and of one orientation, and their edges at the vertex
// pairing up one to one (so the reference's greedy pairing has no choice to make) into a single chain or
// ring of triangles. Then its frame is the angle-weighted sum the SIMD passes compute; every other vertex
// goes through mikktspace_exact.h.
#include "core/mikktspace_fans.h"

#include "core/mikktspace_triangle.h"

#include <algorithm>

namespace wrinkle::mikk {
namespace {

constexpr std::size_t kLargestSimpleFan = 32; // larger fans (rare) take the exact path

// Whether the corners' edges at the vertex pair one to one into one chain or ring. next[j] / prev[j]: the
// welded vertices after and before the vertex in corner j's triangle.
bool formsOneFan(const std::uint32_t* next, const std::uint32_t* prev, std::size_t k) {
    std::int8_t outPartner[kLargestSimpleFan];
    bool hasInPartner[kLargestSimpleFan] = {};
    for (std::size_t j = 0; j < k; ++j) {
        int partners = 0, sameNext = 0, partner = -1;
        for (std::size_t b = 0; b < k; ++b) {
            if (prev[b] == next[j]) ++partners, partner = int(b);
            sameNext += next[b] == next[j];
        }
        if (partners > 1 || (partners == 1 && sameNext > 1)) return false; // the greedy pairing would choose
        outPartner[j] = std::int8_t(partner);
        if (partner >= 0) hasInPartner[partner] = true;
    }
    std::size_t start = 0, starts = 0;
    for (std::size_t j = 0; j < k; ++j)
        if (!hasInPartner[j]) start = j, ++starts;
    if (starts > 1) return false;
    std::size_t visited = 1;
    for (int j = outPartner[start]; j >= 0 && std::size_t(j) != start; j = outPartner[j])
        ++visited;
    return visited == k;
}

} // namespace

Fans gatherFans(const Mesh& mesh, const Weld& weld) {
    Fans fans;
    const std::size_t n = mesh.vertices.size();
    fans.offsets.assign(n + 1, 0);
    for (std::uint32_t index : mesh.indices)
        ++fans.offsets[weld.of(index) + 1];
    for (std::size_t v = 0; v < n; ++v)
        fans.offsets[v + 1] += fans.offsets[v];
    fans.corners.resize(mesh.indices.size());
    std::vector<std::uint32_t> cursor(fans.offsets.begin(), fans.offsets.end() - 1);
    for (std::size_t c = 0; c < mesh.indices.size(); ++c)
        fans.corners[cursor[weld.of(mesh.indices[c])]++] = std::uint32_t(c);
    return fans;
}

std::vector<VertexKind> classifyVertices(const Mesh& mesh, const Weld& weld, const Fans& fans,
                                         std::span<const std::uint8_t> triangleFlags) {
    const std::size_t n = mesh.vertices.size();
    std::vector<VertexKind> kinds(n, VertexKind::Simple);
    if (weld.any()) {
        for (std::size_t v = 0; v < n; ++v) {
            if (weld.representative[v] == v) continue;
            kinds[v] = VertexKind::Twin;
            kinds[weld.representative[v]] = VertexKind::Complex;
        }
    }
    const std::uint32_t* indices = mesh.indices.data();
    std::uint32_t next[kLargestSimpleFan], prev[kLargestSimpleFan];
    for (std::size_t v = 0; v < n; ++v) {
        if (kinds[v] != VertexKind::Simple) continue;
        const std::span<const std::uint32_t> fan = fans.of(std::uint32_t(v));
        if (fan.empty()) {
            kinds[v] = VertexKind::Unused;
            continue;
        }
        if (fan.size() > kLargestSimpleFan) {
            kinds[v] = VertexKind::Complex;
            continue;
        }
        const std::uint8_t orientation = triangleFlags[fan[0] / 3] & kOrientPreserving;
        bool simple = true;
        for (std::size_t j = 0; j < fan.size() && simple; ++j) {
            const std::uint32_t c = fan[j], base = c - c % 3;
            const std::uint8_t flags = triangleFlags[c / 3];
            simple = (flags & (kDegenerate | kGroupWithAny)) == 0 && (flags & kOrientPreserving) == orientation;
            next[j] = weld.of(indices[base + (c + 1) % 3]);
            prev[j] = weld.of(indices[base + (c + 2) % 3]);
        }
        if (!simple || !formsOneFan(next, prev, fan.size())) kinds[v] = VertexKind::Complex;
    }
    return kinds;
}

} // namespace wrinkle::mikk
