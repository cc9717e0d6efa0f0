// MikkTSpace's first step (mmikk/MikkTSpace GenerateSharedVerticesIndexList): vertices whose position,
// normal and fed uv are equal float for float are one vertex to it, whatever their indices. Internal to core.
#pragma once

#include "core/mesh.h"
#include "core/simd_lanes.h"

#include <bit>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

namespace wrinkle::mikk {

struct Buffers;

struct Weld {
    // representative[v]: the vertex all of v's twins point at. Empty when no two vertices weld, the usual
    // case: then every vertex is its own representative.
    std::vector<std::uint32_t> representative;
    std::vector<std::uint8_t> twinnedFlags; // per vertex: 1 when it welds with another (empty when none does)

    std::uint32_t of(std::uint32_t v) const { return representative.empty() ? v : representative[v]; }
    bool twinned(std::uint32_t v) const { return !twinnedFlags.empty() && twinnedFlags[v] != 0; }
    bool any() const { return !representative.empty(); }
};

// A vertex's key, position, normal and fed uv, as two 4-float vectors straight from its first 32 bytes
// (which hold exactly those but v) and with -0 made +0, so that bit equality is float equality. Built in
// registers: assembled in memory 4 bytes at a time and read back as vectors, it stalled on store
// forwarding (the weld's main cost, measured).
struct Key {
    lanes::Float4 low, high;
    bool operator==(const Key& other) const {
        return std::memcmp(&low, &other.low, 16) == 0 && std::memcmp(&high, &other.high, 16) == 0;
    }
};

static_assert(offsetof(Vertex, position) == 0 && offsetof(Vertex, normal) == 12 && offsetof(Vertex, uv) == 24,
              "a key is a vertex's first 8 floats");

WRINKLE_LANE_INLINE bool keyOf(const Vertex& v, bool vGrowsUp, Key& key) {
    std::memcpy(&key.low, &v, 16);
    std::memcpy(&key.high, reinterpret_cast<const char*>(&v) + 16, 16);
    if (!vGrowsUp) key.high[3] = 1.0f - key.high[3];
    key.low += 0.0f; // -0 + 0 = +0
    key.high += 0.0f;
    const lanes::Float4 finite = (key.low - key.low) + (key.high - key.high); // NaN for an infinity or a NaN
    return finite[0] == 0.0f && finite[1] == 0.0f && finite[2] == 0.0f && finite[3] == 0.0f;
}

// Four independent 64-bit products of the key's words (not a chain of eight: its latency was the pass's
// cost), folded and finished as MurmurHash3's fmix64.
WRINKLE_LANE_INLINE std::uint64_t hashOf(const Key& key) {
    using Words = std::uint64_t __attribute__((vector_size(16)));
    const Words low = Words(key.low), high = Words(key.high);
    std::uint64_t h = (low[0] * 0x9e3779b97f4a7c15ull) ^ (low[1] * 0xc2b2ae3d27d4eb4full) ^
                      (high[0] * 0x165667b19e3779f9ull) ^ (high[1] * 0xd6e8feb86659fd93ull);
    h ^= h >> 33;
    h *= 0xff51afd7ed558ccdull;
    h ^= h >> 33;
    h *= 0xc4ceb9fe1a85ec53ull;
    return h ^ (h >> 33);
}

// Welds in two steps, so that the first rides on a pass that reads the vertices anyway: add() hashes a
// vertex's key (from data just loaded, in cache) into one of 2^b buckets by the hash's top bits (about
// 32768 entries each: a few dozen sequential write streams, whose open lines stay in cache); finish()
// welds each bucket in a table small enough for the second-level cache, comparing keys only where the
// stored hashes agree. (One table the
// size of the mesh missed the caches at every vertex: 30 of a 1M-vertex build's 140 ms, measured.)
// Equality is float equality (so -0 welds with +0). A vertex with a NaN or an infinity welds with nothing:
// the reference's grid over the bounding box does not define what it does with them.
class Welder {
  public:
    // usedVertices: how many vertices add() will be called for (each once).
    Welder(const Mesh& mesh, bool vGrowsUp, std::size_t usedVertices, Buffers& buffers);
    // Inline: the triangle pass calls it at every vertex, inside its SIMD loop.
    WRINKLE_LANE_INLINE void add(std::uint32_t v) {
        Key key;
        if (overflow_ || !keyOf(mesh_.vertices[v], vGrowsUp_, key)) return;
        const std::uint64_t h = hashOf(key);
        const std::size_t b = bits_ == 0 ? 0 : std::size_t(h >> (64 - bits_));
        if (fill_[b] == capacity_) overflowed();
        else entries_[b * capacity_ + fill_[b]++] = (h << 32) | v;
    }
    Weld finish();

  private:
    void overflowed();

    const Mesh& mesh_;
    bool vGrowsUp_;
    Buffers& buffers_;
    int bits_;
    std::size_t capacity_;
    std::uint64_t* entries_;  // buffers_.weldEntries: bucket b from b * capacity_
    std::uint32_t* fill_;     // buffers_.weldFill
    bool overflow_ = false;   // a bucket filled up (many equal keys): finish() welds all in one table
};

} // namespace wrinkle::mikk
