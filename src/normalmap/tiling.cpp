// Whether a normal map's edges wrap continuously (see tiling.h).
#include "normalmap/tiling.h"

#include <cmath>

namespace wrinkle::normalmap {
namespace {

glm::vec3 unit(glm::vec3 n) {
    const float length = glm::length(n);
    return length > 0.0f ? n / length : glm::vec3(0.0f, 0.0f, 1.0f);
}

// `along` steps along the axis under test; `across` walks the other one. at(i, j): texel i along, j across.
template <typename At>
AxisSeam seamOf(int along, int across, At at) {
    AxisSeam s;
    if (along < 4 || across < 1) return s;
    double neighbour = 0.0, seam = 0.0, unrelated = 0.0;
    for (int j = 0; j < across; ++j) {
        for (int i = 0; i + 1 < along; ++i) {
            const glm::vec3 d = unit(at(i + 1, j)) - unit(at(i, j));
            neighbour += double(glm::dot(d, d));
        }
        // Three offsets, not one: a pattern whose period divides the offset would look continuous there.
        for (int offset : {along / 4, along / 3, along / 2})
            for (int i = 0; i < along; ++i) {
                const glm::vec3 d = unit(at((i + offset) % along, j)) - unit(at(i, j));
                unrelated += double(glm::dot(d, d));
            }
        const glm::vec3 d = unit(at(0, j)) - unit(at(along - 1, j));
        seam += double(glm::dot(d, d));
    }
    neighbour /= double(along - 1) * double(across);
    unrelated /= 3.0 * double(along) * double(across);
    seam /= double(across);
    if (neighbour <= 0.0) { // a constant map: every seam is continuous, nothing is unrelated
        s.continuous = seam <= 0.0 ? std::optional<bool>(true) : std::nullopt;
        return s;
    }
    s.seam = seam / neighbour;
    s.unrelated = unrelated / neighbour;
    if (s.unrelated >= kMinTilingContrast) s.continuous = s.seam < std::sqrt(s.unrelated);
    return s;
}

} // namespace

TilingEvidence tilingEvidence(const NormalField& field) {
    TilingEvidence e;
    e.x = seamOf(field.width, field.height, [&](int i, int j) { return field.at(i, j); });
    e.y = seamOf(field.height, field.width, [&](int i, int j) { return field.at(j, i); });
    for (const AxisSeam* axis : {&e.x, &e.y}) {
        if (!axis->continuous) continue;
        e.tiles = e.tiles.value_or(true) && *axis->continuous;
    }
    return e;
}

} // namespace wrinkle::normalmap
