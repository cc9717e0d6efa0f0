// Corner lists (mikktspace_fans.h).
#include "core/mikktspace_fans.h"

#include <algorithm>
#include <cstdint>

namespace wrinkle::mikk {
CornerLists gatherCornerLists(std::vector<std::pair<std::uint32_t, std::uint32_t>> vertexCorners, const Weld& weld) {
    for (auto& [vertex, corner] : vertexCorners)
        vertex = weld.of(vertex);
    std::sort(vertexCorners.begin(), vertexCorners.end());
    CornerLists lists;
    lists.offsets.push_back(0);
    for (std::size_t i = 0; i < vertexCorners.size(); ++i) {
        if (i == 0 || vertexCorners[i].first != vertexCorners[i - 1].first) {
            if (i != 0) lists.offsets.push_back(std::uint32_t(i));
            lists.vertices.push_back(vertexCorners[i].first);
        }
        lists.corners.push_back(vertexCorners[i].second);
    }
    if (!vertexCorners.empty()) lists.offsets.push_back(std::uint32_t(vertexCorners.size()));
    return lists;
}

} // namespace wrinkle::mikk
