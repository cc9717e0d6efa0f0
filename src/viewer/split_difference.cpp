#include "viewer/split_difference.h"

#include <cstdio>

#include "compare/metrics.h"

namespace wrinkle::viewer {

namespace {
std::string stateKey(const render::Scene& scene, const render::DrawSettings& left, const render::DrawSettings& right,
                     uint32_t width, uint32_t height) {
    const Camera& c = scene.camera;
    const glm::vec3& l = scene.light.position;
    char text[512];
    std::snprintf(text, sizeof text, "%p %ux%u %a %a %a %a %a %a %a %a %a %a %a %a %a %a", // %a: exact floats
                  scene.objects.empty() ? nullptr : static_cast<const void*>(scene.objects[0].mesh.get()), width,
                  height, c.eye.x, c.eye.y, c.eye.z, c.target.x, c.target.y, c.target.z, c.up.x, c.up.y, c.up.z,
                  c.fovYDegrees, l.x, l.y, l.z, scene.light.intensity);
    auto side = [](const render::DrawSettings& s) {
        return s.mode + "/" + std::to_string(int(s.brdf)) + "/" + s.variant + "/" + std::to_string(int(s.specularAa));
    };
    return text + (" " + side(left) + " " + side(right));
}
} // namespace

std::optional<double> SplitDifference::update(render::RenderSession& session, const render::Scene& scene,
                                              const render::DrawSettings& left, const render::DrawSettings& right,
                                              uint32_t width, uint32_t height, bool now) {
    if (width == 0 || height == 0) return value_;
    std::string key = stateKey(scene, left, right, width, height);
    auto time = std::chrono::steady_clock::now();
    if (key == key_ && value_) return value_;
    if (!now && time - last_ < kInterval) return value_;
    session.waitIdle(); // the headless renders write the uniform slot a window frame may still read
    Image8 a = session.render(scene, left, int(width), int(height));
    Image8 b = session.render(scene, right, int(width), int(height));
    value_ = compare::compareImages(a, b).meanAbs;
    key_ = std::move(key);
    last_ = time;
    return value_;
}

} // namespace wrinkle::viewer
