// One lavapipe context per test binary, validation always on: every GPU test ends by checking that the
// validation layer said nothing.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "gpu/context.h"
#include "gpu/render_target.h"
#include "gpu/shader_compiler.h"
#include "render/renderer.h"

namespace wrinkle::test {

struct GpuWorld {
    std::unique_ptr<gpu::Context> context;
    std::unique_ptr<gpu::ShaderCompiler> compiler;
    std::unique_ptr<render::Renderer> renderer;
};

GpuWorld& gpuWorld();

class GpuTest : public ::testing::Test {
  protected:
    void SetUp() override;
    void TearDown() override;

    gpu::Context& context() { return *gpuWorld().context; }
    render::Renderer& renderer() { return *gpuWorld().renderer; }
    gpu::ShaderCompiler& compiler() { return *gpuWorld().compiler; }

    Image8 render(const render::Scene& scene, const render::DrawSettings& settings, int width, int height,
                  VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT);
    // The scene and settings `wrinkle render ARGV` would draw, drawn at `size` x `size` (ARGV's --size
    // should say the same: it sets the camera's aspect).
    Image8 renderFlags(const std::vector<std::string>& argv, int size);
    ImageF renderLinear(const render::Scene& scene, const render::DrawSettings& settings, int width, int height);

    // For a test that provokes validation messages on purpose: they are expected, not a failure.
    void acceptValidationMessagesSoFar() { messagesAtStart_ = context().validationMessageCount(); }

  private:
    int messagesAtStart_ = 0;
};

} // namespace wrinkle::test
