// Issue 13's GPU-layer defects, each with a test that fails without its fix: synchronization validation is
// on in this fixture (a deliberate hazard is reported), a scene's textures upload in one submit before any
// frame, the mesh cache keeps what frames may read, a bad request leaves the last good one drawable, a
// failed device creation names what it looked for, and the pipeline cache header check.
#include <cstring>
#include <memory>

#include <gtest/gtest.h>

#include "core/error.h"
#include "core/procedural.h"
#include "core/procedural_textures.h"
#include "gpu/gpu_fixture.h"
#include "gpu/pipeline_cache.h"
#include "gpu/texture.h"

namespace wrinkle::test {
namespace {

render::Scene texturedPlanes(int count) {
    render::Scene scene;
    scene.camera.eye = {0.0f, 0.0f, 4.0f};
    for (int i = 0; i < count; ++i) {
        render::SceneObject object;
        object.mesh = std::make_shared<Mesh>(makePlane(2, 0.8f));
        object.model[3] = glm::vec4(float(i) - float(count - 1) * 0.5f, 0.0f, 0.0f, 1.0f);
        // Distinct images (sizes differ): each is its own texture upload.
        object.maps.baseColor = std::make_shared<Image8>(makePatternAlbedo(Pattern::Bricks, 16 << i));
        object.maps.normal = std::make_shared<Image8>(makePatternNormalMap(Pattern::Bricks, 16 << i, 4.0f));
        scene.objects.push_back(object);
    }
    return scene;
}

} // namespace

TEST_F(GpuTest, SynchronizationValidationIsOnAndReportsADeliberateHazard) {
    // Two copies into one buffer with no barrier between them: a WRITE_AFTER_WRITE only synchronization
    // validation reports (core validation accepts it). The count must rise, or the fixture would pass
    // hazards silently, as it did before issue 13.
    gpu::Buffer source(context(), 256, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT);
    gpu::Buffer target(context(), 256, VK_BUFFER_USAGE_TRANSFER_DST_BIT, VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT);
    int before = context().validationMessageCount();
    std::printf("expected: a SYNC-HAZARD-WRITE-AFTER-WRITE message follows, provoked by this test\n");
    context().submitAndWait([&](VkCommandBuffer cmd) {
        VkBufferCopy region{0, 0, 256};
        vkCmdCopyBuffer(cmd, source.get(), target.get(), 1, &region);
        vkCmdCopyBuffer(cmd, source.get(), target.get(), 1, &region);
    });
    int provoked = context().validationMessageCount() - before;
    acceptValidationMessagesSoFar();
    ASSERT_GE(provoked, 1) << "synchronization validation is off in the GPU fixture";
    bool hazard = false;
    for (const auto& message : context().validationMessages())
        hazard = hazard || message.find("SYNC-HAZARD-WRITE-AFTER-WRITE") != std::string::npos;
    EXPECT_TRUE(hazard);
}

TEST_F(GpuTest, TexturedModesMakeNoHazardUnderSynchronizationValidation) {
    // What the issue measured before the fix: 24 messages on vkCmdBlitImage2 for a mip-mapped torus.
    auto scene = texturedPlanes(3);
    for (const char* mode : {"normalmap-tangent", "bump", "fragment"}) render(scene, {mode, Brdf::BlinnPhong, "none"}, 96, 64);
    // TearDown asserts that the count did not move.
}

TEST_F(GpuTest, ASceneTexturesUploadInOneSubmitBeforeTheFrame) {
    auto scene = texturedPlanes(3); // 6 distinct images
    render::DrawSettings settings{"normalmap-tangent", Brdf::BlinnPhong, "none"};
    int before = context().submissionCount();
    renderer().prepare(scene, settings, VK_FORMAT_R8G8B8A8_SRGB, VK_SAMPLE_COUNT_1_BIT);
    EXPECT_EQ(context().submissionCount() - before, 1) << "one submit for every texture of the scene";
    before = context().submissionCount();
    renderer().prepare(scene, settings, VK_FORMAT_R8G8B8A8_SRGB, VK_SAMPLE_COUNT_1_BIT);
    EXPECT_EQ(context().submissionCount() - before, 0) << "prepared once, nothing is uploaded again";
    // The twin: the same images through the one-at-a-time constructor cost a submit each (the old path).
    before = context().submissionCount();
    for (const auto& object : scene.objects) {
        const Image8& image = *object.maps.baseColor;
        gpu::TextureDesc desc;
        desc.width = uint32_t(image.width), desc.height = uint32_t(image.height);
        gpu::Texture texture(context(), desc, image.pixels.data());
    }
    EXPECT_EQ(context().submissionCount() - before, 3);
}

TEST_F(GpuTest, TheMeshCacheKeepsEveryMeshItUploadedUntilReleased) {
    render::DrawSettings settings{"fragment", Brdf::BlinnPhong, "none"};
    renderer().releaseUnusedMeshes(); // what earlier tests left
    std::size_t atStart = renderer().meshCount();
    const Mesh* firstAddress = nullptr;
    {
        auto scene = texturedPlanes(1);
        firstAddress = scene.objects[0].mesh.get();
        render(scene, settings, 32, 32);
    } // the scene, and the test's last reference to its mesh, are gone
    // Still cached and alive: a new mesh cannot take its address while a frame might read its buffers.
    EXPECT_EQ(renderer().meshCount(), atStart + 1);
    auto next = texturedPlanes(1);
    EXPECT_NE(next.objects[0].mesh.get(), firstAddress);
    render(next, settings, 32, 32);
    EXPECT_EQ(renderer().meshCount(), atStart + 2);
    renderer().releaseUnusedMeshes();
    EXPECT_EQ(renderer().meshCount(), atStart + 1) << "only the mesh a scene still holds stays";
}

TEST_F(GpuTest, ABadRequestThrowsBeforeRecordingAndTheLastGoodOneStillDraws) {
    auto scene = texturedPlanes(1);
    render::DrawSettings good{"normalmap-tangent", Brdf::BlinnPhong, "none"};
    Image8 before = render(scene, good, 64, 48);
    EXPECT_THROW(renderer().prepare(scene, {"fragment", Brdf::BlinnPhong, "flip-green"}, VK_FORMAT_R8G8B8A8_SRGB,
                                    VK_SAMPLE_COUNT_1_BIT),
                 Error);
    EXPECT_THROW(renderer().prepare(scene, {"nosuch", Brdf::BlinnPhong, "none"}, VK_FORMAT_R8G8B8A8_SRGB,
                                    VK_SAMPLE_COUNT_1_BIT),
                 Error);
    auto untextured = scene;
    auto bare = std::make_shared<Mesh>(*untextured.objects[0].mesh);
    bare->hasUvs = false;
    untextured.objects[0].mesh = bare;
    // recordDraws of something never prepared (this mesh was never uploaded) records nothing and says so.
    context().submitAndWait([&](VkCommandBuffer cmd) {
        EXPECT_THROW(renderer().recordDraws(cmd, VK_FORMAT_R8G8B8A8_SRGB, VK_SAMPLE_COUNT_1_BIT, 1.0f, untextured,
                                            {"debug-uv", Brdf::BlinnPhong, "none"}),
                     std::logic_error);
    });
    // A mesh without uvs is no longer a bad request: it is drawn in the fallback mode.
    EXPECT_NO_THROW(renderer().prepare(untextured, good, VK_FORMAT_R8G8B8A8_SRGB, VK_SAMPLE_COUNT_1_BIT));
    EXPECT_EQ(render::settingsFor(good, untextured.objects[0]).mode, render::kFallbackMode);
    EXPECT_EQ(render::settingsFor(good, scene.objects[0]).mode, good.mode);
    Image8 after = render(scene, good, 64, 48);
    EXPECT_EQ(before.pixels, after.pixels);
}

TEST(GpuContext, AFailedDeviceChoiceNamesWhatItLookedForAndFreesTheInstance) {
    gpu::ContextOptions options;
    options.validation = true;
    options.printValidationMessages = false;
    options.deviceName = "no such device";
    try {
        gpu::Context context(options);
        FAIL() << "a device named 'no such device' was found";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("no Vulkan 1.3 device matches --device 'no such device'"),
                  std::string::npos)
            << e.what();
    }
    // The instance and messenger made before the throw were destroyed (no leak; checked under ASan by
    // hand): a following context of the same process starts cleanly.
    options.deviceName.clear();
    gpu::Context context(options);
    EXPECT_EQ(context.validationMessageCount(), 0);
}

TEST_F(GpuTest, PipelineCacheHeadersOfAnotherDriverOrDeviceAreRefused) {
    const VkPhysicalDeviceProperties& device = context().properties();
    gpu::PipelineCache cache(context(), std::nullopt);
    std::size_t size = 0;
    ASSERT_EQ(vkGetPipelineCacheData(context().device(), cache.get(), &size, nullptr), VK_SUCCESS);
    std::string bytes(size, '\0');
    ASSERT_EQ(vkGetPipelineCacheData(context().device(), cache.get(), &size, bytes.data()), VK_SUCCESS);
    EXPECT_EQ(gpu::pipelineCacheHeaderProblem(bytes, device), std::nullopt) << "the driver's own data is refused";
    EXPECT_NE(gpu::pipelineCacheHeaderProblem(bytes.substr(0, 10), device), std::nullopt);
    std::string otherDriver = bytes;
    otherDriver[16] = char(otherDriver[16] ^ 0x5a);
    EXPECT_EQ(gpu::pipelineCacheHeaderProblem(otherDriver, device), "it was written by another driver version");
    std::string otherDevice = bytes;
    otherDevice[12] = char(otherDevice[12] ^ 1);
    EXPECT_EQ(gpu::pipelineCacheHeaderProblem(otherDevice, device), "it was written for another device");
    EXPECT_EQ(gpu::PipelineCache::fileFor("/c", device).parent_path(), "/c");
}

} // namespace wrinkle::test
