// MikkTSpace's weld (mikktspace_weld.h) as one hash table over the vertices: open addressing, each slot a
// 32-bit tag of the key's hash beside the vertex index, so that a probe reads the vertex array only on a
// tag match (a twin, or one collision in 4 billion). The reference sorts corners into a grid instead; the
// equivalence classes are the same for finite input.
#include "core/mikktspace_weld.h"

#include "core/mikktspace_triangle.h"

#include <bit>
#include <cmath>
#include <cstring>

namespace wrinkle::mikk {
namespace {

struct Key {
    float values[8]; // position, normal, fed uv; -0 made +0 so that bit equality is float equality
    bool operator==(const Key& other) const { return std::memcmp(values, other.values, sizeof values) == 0; }
};

bool keyOf(const Vertex& v, bool vGrowsUp, Key& key) {
    const glm::vec2 uv = fedUv(v.uv, vGrowsUp);
    const float raw[8] = {v.position.x, v.position.y, v.position.z, v.normal.x, v.normal.y, v.normal.z, uv.x, uv.y};
    for (int i = 0; i < 8; ++i) {
        if (!std::isfinite(raw[i])) return false;
        key.values[i] = raw[i] + 0.0f; // -0 + 0 = +0
    }
    return true;
}

std::uint64_t hashOf(const Key& key) {
    std::uint32_t words[8];
    std::memcpy(words, key.values, sizeof words);
    std::uint64_t h = 0x9e3779b97f4a7c15ull;
    for (std::uint32_t w : words)
        h = (h ^ w) * 0xff51afd7ed558ccdull;
    return h ^ (h >> 29);
}

} // namespace

Weld weldIdenticalVertices(const Mesh& mesh, bool vGrowsUp) {
    Weld weld;
    const std::size_t n = mesh.vertices.size();
    if (n < 2) return weld;
    const std::size_t capacity = std::bit_ceil(2 * n);
    const std::size_t mask = capacity - 1;
    // Slot: tag (high 32 bits, never 0) and index + 1 (low 32 bits); 0 is empty.
    std::vector<std::uint64_t> slots(capacity, 0);
    std::vector<std::uint32_t> representative;
    Key key, other;
    for (std::size_t v = 0; v < n; ++v) {
        if (!keyOf(mesh.vertices[v], vGrowsUp, key)) continue;
        const std::uint64_t h = hashOf(key);
        const std::uint64_t tag = (h >> 32) | 1u;
        for (std::size_t s = std::size_t(h) & mask;; s = (s + 1) & mask) {
            const std::uint64_t slot = slots[s];
            if (slot == 0) {
                slots[s] = tag << 32 | std::uint64_t(v + 1);
                break;
            }
            if (slot >> 32 != tag) continue;
            const auto first = std::uint32_t(slot & 0xffffffffu) - 1;
            if (keyOf(mesh.vertices[first], vGrowsUp, other) && other == key) {
                if (representative.empty()) {
                    representative.resize(n);
                    for (std::size_t i = 0; i < n; ++i)
                        representative[i] = std::uint32_t(i);
                }
                representative[v] = first;
                ++weld.twins;
                break;
            }
        }
    }
    weld.representative = std::move(representative);
    return weld;
}

} // namespace wrinkle::mikk
