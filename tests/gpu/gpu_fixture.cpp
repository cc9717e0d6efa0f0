#include "gpu/gpu_fixture.h"

#include <cstdlib>

#include "request/render_request.h"
#include "gpu/shader_compiler.h"

namespace wrinkle::test {

GpuWorld& gpuWorld() {
    static GpuWorld world = [] {
        GpuWorld w;
        gpu::ContextOptions options;
        options.validation = true; // always: the suite fails on any validation message
        w.context = std::make_unique<gpu::Context>(options);
        w.compiler = std::make_unique<gpu::ShaderCompiler>(gpu::findShaderDir(std::nullopt));
        w.renderer = std::make_unique<render::Renderer>(*w.context, *w.compiler);
        return w;
    }();
    return world;
}

void GpuTest::SetUp() { messagesAtStart_ = context().validationMessageCount(); }

void GpuTest::TearDown() {
    EXPECT_EQ(context().validationMessageCount(), messagesAtStart_)
        << "the validation layer reported messages during this test (printed above)";
}

Image8 GpuTest::renderFlags(const std::vector<std::string>& argv, int size) {
    request::Args args(argv, request::renderSwitchNames(), request::renderOptionNames());
    request::RenderRequest request = request::parseRenderRequest(args);
    return render(request.scene, request.settings, size, size);
}

Image8 GpuTest::render(const render::Scene& scene, const render::DrawSettings& settings, int width, int height,
                       VkSampleCountFlagBits samples) {
    gpu::RenderTarget target(context(), {uint32_t(width), uint32_t(height), gpu::ColorEncoding::Srgb8, samples});
    return renderer().render(target, scene, settings);
}

ImageF GpuTest::renderLinear(const render::Scene& scene, const render::DrawSettings& settings, int width,
                             int height) {
    gpu::RenderTarget target(context(), {uint32_t(width), uint32_t(height), gpu::ColorEncoding::LinearHalf,
                                         VK_SAMPLE_COUNT_1_BIT});
    return renderer().renderLinear(target, scene, settings);
}

} // namespace wrinkle::test
