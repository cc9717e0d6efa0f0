// The cells of Khronos' NormalTangentTest and NormalTangentMirrorTest, found from the model's geometry:
// each row holds a "geometry" cell (a real hemisphere on a plate) followed by flat, normal-mapped cells
// that must shade like it. Found by welding vertices and taking connected components, so the test does
// not depend on how the file orders or names its parts.
#pragma once

#include <vector>

#include <glm/glm.hpp>

#include "io/gltf/loader.h"

namespace wrinkle::test {

struct Cell {
    glm::vec3 lo, hi; // world-space bounds
    bool geometry;    // true: the real hemisphere; false: a flat normal-mapped quad
    glm::vec3 centre() const { return (lo + hi) * 0.5f; }
};

struct CellPair {
    Cell geometry, mapped;
};

// Every geometry cell paired with each flat cell to its right in the same row, up to the next geometry
// cell. Labels and other non-square parts are ignored.
std::vector<CellPair> findCellPairs(const io::GltfScene& scene);

} // namespace wrinkle::test
