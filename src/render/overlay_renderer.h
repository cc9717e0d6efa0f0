// The viewer's on-screen UI drawn over the scene (issue 18): indexed, alpha-blended 2D triangles with
// clip rectangles and one font atlas — what Dear ImGui hands a backend, in plain structs, so that ImGui
// stays in src/viewer and this layer knows nothing of it. Our own backend rather than the one Debian ships
// (libimgui-dev 1.86's imgui_impl_vulkan): that one needs a VkRenderPass where wrinkle renders with
// dynamic rendering, uploads its fonts with a queue wait of its own and builds its shaders from embedded
// SPIR-V; this one goes through the renderer's shader compiler, texture upload and pipeline builder.
#pragma once

#include <cstdint>
#include <vector>

#include <vulkan/vulkan.h>

#include "core/image.h"
#include "gpu/context.h"
#include "gpu/handle.h"
#include "gpu/resources.h"
#include "gpu/shader_compiler.h"
#include "gpu/swapchain.h"
#include "gpu/texture.h"

namespace wrinkle::render {

// The layout of ImDrawVert (imgui.h): position in pixels, atlas uv, sRGB colour packed R, G, B, A.
struct OverlayVertex {
    float x, y;
    float u, v;
    uint32_t rgba;
};

struct OverlayCommand {
    float clipMinX, clipMinY, clipMaxX, clipMaxY; // in the same pixels as the vertices
    uint32_t indexCount;
    uint32_t firstIndex;
    int32_t vertexOffset;
};

struct OverlayDrawData {
    std::vector<OverlayVertex> vertices;
    std::vector<uint16_t> indices; // ImDrawIdx
    std::vector<OverlayCommand> commands;
    float originX = 0, originY = 0;     // the display's top-left in vertex units
    float width = 0, height = 0;        // the display's size in vertex units
    float scaleX = 1, scaleY = 1;       // framebuffer pixels per vertex unit (HiDPI)
};

class OverlayRenderer {
  public:
    // `fontAtlas`: RGBA8, white with coverage in alpha. `colorFormat`: the target's (a colour attachment
    // alone, no depth: the swapchain's overlay pass).
    OverlayRenderer(const gpu::Context& context, gpu::ShaderCompiler& compiler, VkFormat colorFormat,
                    const Image8& fontAtlas, VkPipelineCache cache = VK_NULL_HANDLE);
    ~OverlayRenderer();
    OverlayRenderer(const OverlayRenderer&) = delete;
    OverlayRenderer& operator=(const OverlayRenderer&) = delete;

    // Records `data` into the rendering open on `cmd` (a target of `extent` pixels); `frameSlot` picks the
    // vertex and index buffers of that frame in flight (whose previous frame the swapchain has waited for).
    void record(VkCommandBuffer cmd, VkExtent2D extent, const OverlayDrawData& data, uint32_t frameSlot);

  private:
    struct SlotBuffers {
        gpu::Buffer vertices, indices;
    };
    void ensureCapacity(SlotBuffers& slot, std::size_t vertexBytes, std::size_t indexBytes);

    const gpu::Context& context_;
    gpu::Texture font_;
    gpu::Handle<VkDescriptorSetLayout> setLayout_;
    gpu::Handle<VkPipelineLayout> pipelineLayout_;
    gpu::Handle<VkDescriptorPool> pool_;
    VkDescriptorSet set_ = VK_NULL_HANDLE;
    gpu::Handle<VkPipeline> pipeline_;
    SlotBuffers slots_[gpu::kFramesInFlight];
};

} // namespace wrinkle::render
