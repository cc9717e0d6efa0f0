#include "gpu/gltf_cells.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <tuple>

#include "core/spaces.h"

namespace wrinkle::test {
namespace {

struct UnionFind {
    std::vector<int> parent;
    explicit UnionFind(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
    int find(int x) {
        while (parent[std::size_t(x)] != x) x = parent[std::size_t(x)] = parent[std::size_t(parent[std::size_t(x)])];
        return x;
    }
    void join(int a, int b) { parent[std::size_t(find(a))] = find(b); }
};

// Connected parts of all draws, vertices welded by world position (the tangent builder's splits and the
// file's uv seams must not cut a part in two).
std::vector<Cell> parts(const io::GltfScene& scene) {
    std::map<std::tuple<long, long, long>, int> weld;
    std::vector<glm::vec3> positions;
    std::vector<std::pair<int, int>> edges;
    for (const io::GltfDraw& draw : scene.draws) {
        const Mesh& mesh = *io::drawnMesh(scene, draw);
        std::vector<int> id(mesh.vertices.size());
        for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
            glm::vec3 p = transformPoint(draw.model, mesh.vertices[i].position);
            auto key = std::make_tuple(std::lround(p.x * 1e4), std::lround(p.y * 1e4), std::lround(p.z * 1e4));
            auto [it, added] = weld.emplace(key, int(positions.size()));
            if (added) positions.push_back(p);
            id[i] = it->second;
        }
        for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3)
            for (int k = 1; k < 3; ++k) edges.emplace_back(id[mesh.indices[t]], id[mesh.indices[t + std::size_t(k)]]);
    }
    UnionFind sets(positions.size());
    for (auto [a, b] : edges) sets.join(a, b);
    std::map<int, Cell> byRoot;
    for (std::size_t i = 0; i < positions.size(); ++i) {
        auto [it, added] = byRoot.emplace(sets.find(int(i)), Cell{positions[i], positions[i], false});
        it->second.lo = glm::min(it->second.lo, positions[i]);
        it->second.hi = glm::max(it->second.hi, positions[i]);
    }
    std::vector<Cell> out;
    for (auto& [root, cell] : byRoot) out.push_back(cell);
    return out;
}

} // namespace

std::vector<CellPair> findCellPairs(const io::GltfScene& scene) {
    std::vector<Cell> cells;
    for (Cell cell : parts(scene)) {
        glm::vec3 size = cell.hi - cell.lo;
        if (size.x <= 0.0f || std::abs(size.x - size.y) > 0.05f * size.x) continue; // labels, the base
        cell.geometry = size.z > 0.1f * size.x; // a hemisphere stands out of its plate
        cells.push_back(cell);
    }
    std::sort(cells.begin(), cells.end(), [](const Cell& a, const Cell& b) {
        float rowA = std::round(a.centre().y * 100.0f), rowB = std::round(b.centre().y * 100.0f);
        return rowA != rowB ? rowA > rowB : a.centre().x < b.centre().x;
    });
    std::vector<CellPair> pairs;
    for (std::size_t i = 0; i < cells.size(); ++i) {
        if (!cells[i].geometry) continue;
        for (std::size_t j = i + 1; j < cells.size() && !cells[j].geometry; ++j) {
            if (std::abs(cells[j].centre().y - cells[i].centre().y) > 0.25f * (cells[i].hi.y - cells[i].lo.y)) break;
            pairs.push_back({cells[i], cells[j]});
        }
    }
    return pairs;
}

} // namespace wrinkle::test
