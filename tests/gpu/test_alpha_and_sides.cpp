// glTF 2.0 §3.9.4-3.9.5 as the renderer draws them: alphaMode MASK drops the fragments below the cutoff
// (and only masked materials carry the discard), doubleSided draws back faces lit from their own side.
#include <cstdio>
#include <memory>

#include <gtest/gtest.h>

#include "compare/metrics.h"
#include "core/procedural.h"
#include "gpu/gpu_fixture.h"

namespace wrinkle::test {
namespace {

constexpr int kSize = 96;

// The plane filling most of the image, its base colour texture opaque on the right half, alpha 0.2 on
// the left half.
render::Scene halfTransparentPlane() {
    render::Scene scene;
    scene.camera.eye = {0.0f, 0.0f, 3.2f};
    scene.light.position = {0.5f, 1.0f, 4.0f};
    render::SceneObject object;
    object.mesh = std::make_shared<Mesh>(makePlane(4));
    auto texture = std::make_shared<Image8>(64, 64, 4, 255);
    for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 32; ++x) texture->at(x, y, 3) = 51;
    object.maps.baseColor = texture;
    object.material.baseColor = glm::vec3(1.0f);
    scene.objects.push_back(std::move(object));
    return scene;
}

TEST_F(GpuTest, AlphaMaskDropsTheFragmentsBelowTheCutoffAndOnlyThose) {
    render::Scene scene = halfTransparentPlane();
    const render::DrawSettings fragment{"fragment", Brdf::BlinnPhong, "none"};
    long long opaque = compare::count(compare::foregroundMask(render(scene, fragment, kSize, kSize)));
    scene.objects[0].alphaMask = true;
    scene.objects[0].alphaCutoff = 0.5f;
    long long masked = compare::count(compare::foregroundMask(render(scene, fragment, kSize, kSize)));
    std::printf("opaque %lld, masked %lld pixels\n", opaque, masked);
    // The plane's square, measured 82 x 82 = 6724 pixels (was: more than half the image, 4608).
    EXPECT_NEAR(double(opaque), 6724.0, 135.0);
    EXPECT_NEAR(double(masked) / double(opaque), 0.5, 0.03) << "masked " << masked << " of " << opaque;
    scene.objects[0].alphaCutoff = 0.1f; // twin: below the texture's 0.2 nothing is dropped
    EXPECT_EQ(compare::count(compare::foregroundMask(render(scene, fragment, kSize, kSize))), opaque);
}

TEST_F(GpuTest, DoubleSidedDrawsBackFacesAndSingleSidedCullsThem) {
    render::Scene scene = halfTransparentPlane();
    scene.camera.eye = {0.0f, 0.0f, -3.2f}; // behind the plane, which faces +z
    scene.light.position = {0.5f, 1.0f, -4.0f};
    const render::DrawSettings fragment{"fragment", Brdf::BlinnPhong, "none"};
    EXPECT_EQ(compare::count(compare::foregroundMask(render(scene, fragment, kSize, kSize))), 0);
    scene.objects[0].doubleSided = true;
    Image8 back = render(scene, fragment, kSize, kSize);
    std::printf("back %lld pixels, centre red %d\n", compare::count(compare::foregroundMask(back)),
                int(back.at(kSize / 2, kSize / 2, 0)));
    // The same square from behind, measured 6724 pixels (was: more than half the image).
    EXPECT_NEAR(double(compare::count(compare::foregroundMask(back))), 6724.0, 135.0);
    // Lit from its own side: the flipped normal faces the light behind the plane, so the centre is bright
    // (measured 255; unflipped, N.L < 0 would leave the ambient term alone, dark).
    EXPECT_GT(int(back.at(kSize / 2, kSize / 2, 0)), 120);
}

} // namespace
} // namespace wrinkle::test
