// The viewer's target: a swapchain on a window surface, recreated on resize, plus the per-frame
// synchronisation of two frames in flight (synchronization2), and screenshots through a readback buffer.
#pragma once

#include <functional>
#include <optional>
#include <vector>

#include <vulkan/vulkan.h>

#include "core/image.h"
#include "gpu/context.h"
#include "gpu/handle.h"
#include "gpu/resources.h"

namespace wrinkle::gpu {

constexpr uint32_t kFramesInFlight = 2;

class Swapchain {
  public:
    // Takes ownership of `surface`. `presentMode` is a preference; FIFO (always present) is the fallback.
    Swapchain(const Context& context, VkSurfaceKHR surface, VkExtent2D extent, VkPresentModeKHR presentMode);
    ~Swapchain();
    Swapchain(const Swapchain&) = delete;
    Swapchain& operator=(const Swapchain&) = delete;

    VkFormat format() const { return format_; }
    VkExtent2D extent() const { return extent_; }
    VkPresentModeKHR presentMode() const { return presentMode_; }
    // Whether the surface lets its images be copied out (TRANSFER_SRC usage): without it, no screenshots.
    bool canScreenshot() const { return canScreenshot_; }

    // Records `passes.scene` between beginRendering/endRendering of the next image (colour and depth,
    // cleared), then `passes.overlay` in a second rendering of the colour attachment alone (loaded, no
    // depth), and presents it. Returns false (and draws nothing) when the window is minimised or the
    // swapchain had to be recreated; `extent` is the window's current framebuffer size. With `screenshot`
    // (only where canScreenshot()), the pixels are returned in it (RGBA order whatever the swapchain's,
    // sRGB-encoded bytes): copied between the two passes, so the overlay is not in it, unless
    // `passes.overlayInScreenshot`, when they are copied after the overlay (what was presented).
    //
    // Everything that can fail for a reason a person caused (a mode, a texture, a shader) must be prepared
    // before this is called. Should a pass throw anyway, the frame is still submitted and presented (cleared,
    // with nothing drawn), so its fence, semaphores and image stay consistent, and the error is rethrown.
    struct Passes {
        // Recorded before any rendering begins (the ray tracers' compute dispatch, the frame timer's start);
        // may be empty.
        std::function<void(VkCommandBuffer, uint32_t frameSlot)> beforeRendering;
        std::function<void(VkCommandBuffer, uint32_t frameSlot)> scene;
        std::function<void(VkCommandBuffer, uint32_t frameSlot)> overlay; // may be empty
        bool overlayInScreenshot = false;
        // Outside any rendering, just after the scene pass (the frame timer's end).
        std::function<void(VkCommandBuffer, uint32_t frameSlot)> afterScene;
    };
    bool drawFrame(VkExtent2D extent, const float clear[4], const Passes& passes, Image8* screenshot = nullptr);
    int recreations() const { return recreations_; }

  private:
    struct Frame {
        VkCommandBuffer commands = VK_NULL_HANDLE;
        Handle<VkFence> done;
        Handle<VkSemaphore> imageReady;
        Image depth; // one per frame in flight: two frames never share an attachment
    };

    void create(VkExtent2D extent);
    void destroySwapchain();
    // The steps of one frame, in order.
    std::optional<uint32_t> acquire(Frame& frame, VkExtent2D extent);
    void record(Frame& frame, uint32_t imageIndex, const float clear[4], const Passes& passes, bool screenshot);
    void recordPasses(VkCommandBuffer cmd, uint32_t slot, uint32_t imageIndex, const Passes& passes,
                      bool screenshot, bool& rendering);
    void beginAttachments(VkCommandBuffer cmd, const Frame& frame, uint32_t imageIndex, const float clear[4]) const;
    void beginOverlay(VkCommandBuffer cmd, uint32_t imageIndex, bool afterCopy) const;
    void setFullViewport(VkCommandBuffer cmd) const;
    void recordScreenshotCopy(VkCommandBuffer cmd, VkImage image) const;
    VkResult submitAndPresent(Frame& frame, uint32_t imageIndex);
    void readScreenshot(const Frame& frame, Image8& screenshot) const;

    const Context& context_;
    VkSurfaceKHR surface_ = VK_NULL_HANDLE;
    VkSwapchainKHR swapchain_ = VK_NULL_HANDLE;
    VkFormat format_ = VK_FORMAT_UNDEFINED;
    VkExtent2D extent_{0, 0};
    VkPresentModeKHR wantedMode_ = VK_PRESENT_MODE_FIFO_KHR;
    VkPresentModeKHR presentMode_ = VK_PRESENT_MODE_FIFO_KHR;
    bool canScreenshot_ = false;
    std::vector<VkImage> images_;
    std::vector<Handle<VkImageView>> views_;
    std::vector<Handle<VkSemaphore>> renderDone_; // one per swapchain image
    Buffer screenshotBuffer_;

    Handle<VkCommandPool> pool_;
    Frame frames_[kFramesInFlight];
    uint32_t frameIndex_ = 0;
    int recreations_ = 0;
};

} // namespace wrinkle::gpu
