// MikkTSpace's first step (mmikk/MikkTSpace GenerateSharedVerticesIndexList): vertices whose position,
// normal and fed uv are equal float for float are one vertex to it, whatever their indices. Internal to core.
#pragma once

#include "core/mesh.h"

#include <cstdint>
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
    void add(std::uint32_t v);
    Weld finish();

  private:
    const Mesh& mesh_;
    bool vGrowsUp_;
    Buffers& buffers_;
    int bits_;
    std::size_t capacity_;
    bool overflow_ = false; // a bucket filled up (many equal keys): finish() welds all in one table
};

} // namespace wrinkle::mikk
