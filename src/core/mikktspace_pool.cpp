// The vertex pool of the MikkTSpace triangle pass (mikktspace_pool.h): corner counts, blocks, and the
// framing of a vertex once all its corners are in.
#include "core/mikktspace_pool.h"

#include "core/error.h"
#include "core/mikktspace_fans.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace wrinkle::mikk {

// Four streams over four quarters of the indices: neighbouring corners mostly share vertices, so a
// single stream's increments wait on each other through memory (measured 14 ms for 6M corners, one
// stream; four break the chains).
std::size_t countCorners(const Mesh& mesh, std::vector<VertexState>& states, std::vector<std::uint32_t>& unused) {
    states.assign(mesh.vertices.size(), VertexState{});
    const std::size_t n = mesh.vertices.size(), count = mesh.indices.size(), quarter = count / 4;
    const std::uint32_t* indices = mesh.indices.data();
    std::uint32_t largest = 0;
    for (std::size_t i = 0; i < quarter; ++i) {
        const std::uint32_t a = indices[i], b = indices[quarter + i], c = indices[2 * quarter + i], d = indices[3 * quarter + i];
        largest = std::max(largest, std::max(std::max(a, b), std::max(c, d)));
        if (largest >= n) break;
        ++states[a].remaining, ++states[b].remaining, ++states[c].remaining, ++states[d].remaining;
    }
    for (std::size_t i = 4 * quarter; i < count && largest < n; ++i) {
        largest = std::max(largest, indices[i]);
        if (largest < n) ++states[indices[i]].remaining;
    }
    if (count != 0 && largest >= n) {
        states.clear();
        throw Error("mesh index " + std::to_string(largest) + " is out of range (" + std::to_string(n) + " vertices)");
    }
    for (std::size_t v = 0; v < n; ++v)
        if (states[v].remaining == 0) unused.push_back(std::uint32_t(v));
    return n - unused.size();
}

std::uint32_t VertexPool::grow() {
    storage_.emplace_back();
    std::memset(&storage_.back(), 0, sizeof(VertexBlock));
    blocks_ = storage_.data();
    return std::uint32_t(storage_.size());
}

void VertexPool::handOver(std::uint32_t vertex, const VertexBlock& b) {
    if (b.count > kBlockCorners) {
        result_.overflowed.push_back(vertex);
        return;
    }
    for (std::size_t j = 0; j < b.count; ++j)
        result_.complexCorners.emplace_back(vertex, b.corners[j]);
}

} // namespace wrinkle::mikk
