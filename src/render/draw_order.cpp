// Draw order for glTF 2.0 §3.9.4 alphaMode BLEND: "blended" surfaces composited over what lies behind them
// need everything behind them drawn first: the opaque objects, then the blended ones back to front.
#include "render/renderer.h"

#include <algorithm>

#include "core/spaces.h"

namespace wrinkle::render {

std::vector<std::size_t> drawOrder(const Scene& scene, const std::vector<glm::vec3>& centres, bool sortBlended) {
    std::vector<std::size_t> order, blended;
    for (std::size_t i = 0; i < scene.objects.size(); ++i) (scene.objects[i].alphaBlend ? blended : order).push_back(i);
    if (sortBlended) {
        const glm::vec3 forward = glm::normalize(scene.camera.target - scene.camera.eye);
        std::vector<float> depth(scene.objects.size(), 0.0f);
        for (std::size_t i : blended)
            depth[i] = glm::dot(transformPoint(scene.objects[i].model, centres[i]) - scene.camera.eye, forward);
        std::stable_sort(blended.begin(), blended.end(), [&](std::size_t a, std::size_t b) { return depth[a] > depth[b]; });
    }
    order.insert(order.end(), blended.begin(), blended.end());
    return order;
}

} // namespace wrinkle::render
