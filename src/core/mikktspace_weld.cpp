// MikkTSpace's weld (mikktspace_weld.h): buckets of hashed keys, each welded in a small table. The
// reference sorts corners into a grid instead; the classes are the same for finite input.
#include "core/mikktspace_weld.h"

#include "core/mikktspace_scratch.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstddef>
#include <cstring>

namespace wrinkle::mikk {
namespace {

void link(Weld& weld, std::uint32_t v, std::uint32_t first, std::size_t n) {
    if (weld.representative.empty()) {
        weld.representative.resize(n);
        for (std::size_t i = 0; i < n; ++i)
            weld.representative[i] = std::uint32_t(i);
        weld.twinnedFlags.assign(n, 0);
    }
    weld.representative[v] = first;
    weld.twinnedFlags[v] = weld.twinnedFlags[first] = 1;
}

// Entry: the hash's low 32 bits beside the vertex. The first entry with a key becomes its class's
// representative (every later twin's probe meets it first).
std::uint32_t vertexOf(std::uint64_t entry) { return std::uint32_t(entry); }
std::uint32_t tagOf(std::uint64_t entry) { return std::uint32_t(entry >> 32); }

// Entries into an open-addressing table of entry numbers + 1.
template <typename Slot>
void weldEntries(const Mesh& mesh, bool vGrowsUp, const std::uint64_t* entries, std::size_t count,
                 std::vector<Slot>& table, Weld& weld) {
    const std::size_t mask = std::bit_ceil(2 * count + 1) - 1;
    table.assign(mask + 1, 0);
    Key key, other;
    for (std::size_t i = 0; i < count; ++i) {
        const std::uint32_t tag = tagOf(entries[i]);
        for (std::size_t s = (tag >> 7) & mask;; s = (s + 1) & mask) {
            if (table[s] == 0) {
                table[s] = Slot(i + 1);
                break;
            }
            const std::uint64_t first = entries[table[s] - 1];
            if (tagOf(first) != tag) continue;
            keyOf(mesh.vertices[vertexOf(entries[i])], vGrowsUp, key);
            keyOf(mesh.vertices[vertexOf(first)], vGrowsUp, other);
            if (key == other) {
                link(weld, vertexOf(entries[i]), vertexOf(first), mesh.vertices.size());
                break;
            }
        }
    }
}

} // namespace

Welder::Welder(const Mesh& mesh, bool vGrowsUp, std::size_t usedVertices, Buffers& buffers)
    : mesh_(mesh), vGrowsUp_(vGrowsUp), buffers_(buffers),
      bits_(std::clamp(int(std::bit_width(usedVertices)) - 15, 0, 16)) {
    const std::size_t buckets = std::size_t(1) << bits_, expected = usedVertices / buckets;
    capacity_ = expected + expected / 2 + 64; // < 65535: 16-bit slots do
    buffers_.weldEntries.resize(buckets * capacity_);
    buffers_.weldFill.assign(buckets, 0);
    entries_ = buffers_.weldEntries.data();
    fill_ = buffers_.weldFill.data();
}

void Welder::overflowed() { overflow_ = true; }

Weld Welder::finish() {
    Weld weld;
    std::vector<std::uint64_t>& entries = buffers_.weldEntries;
    if (overflow_) { // every finite vertex some corner uses, in one table
        std::vector<std::uint8_t> used(mesh_.vertices.size(), 0);
        for (std::uint32_t index : mesh_.indices)
            used[index] = 1;
        entries.clear();
        Key key;
        for (std::size_t v = 0; v < used.size(); ++v)
            if (used[v] != 0 && keyOf(mesh_.vertices[v], vGrowsUp_, key)) entries.push_back((hashOf(key) << 32) | v);
        std::vector<std::uint32_t> table;
        weldEntries(mesh_, vGrowsUp_, entries.data(), entries.size(), table, weld);
        return weld;
    }
    for (std::size_t b = 0; b < buffers_.weldFill.size(); ++b)
        weldEntries(mesh_, vGrowsUp_, entries.data() + b * capacity_, buffers_.weldFill[b], buffers_.weldTable, weld);
    return weld;
}

} // namespace wrinkle::mikk
