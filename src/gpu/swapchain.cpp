#include "gpu/swapchain.h"

#include <algorithm>
#include <cstring>

#include "core/error.h"
#include "gpu/check.h"
#include "gpu/render_target.h"

namespace wrinkle::gpu {

namespace {
Handle<VkSemaphore> makeSemaphore(VkDevice device) {
    VkSemaphoreCreateInfo info{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
    VkSemaphore semaphore = VK_NULL_HANDLE;
    WRINKLE_VK(vkCreateSemaphore(device, &info, nullptr, &semaphore));
    return {semaphore, [device](VkSemaphore s) { vkDestroySemaphore(device, s, nullptr); }};
}

// sRGB formats first: shading is linear and the swapchain encodes, exactly as the offscreen target does.
VkSurfaceFormatKHR chooseFormat(const std::vector<VkSurfaceFormatKHR>& formats) {
    for (VkFormat wanted : {VK_FORMAT_B8G8R8A8_SRGB, VK_FORMAT_R8G8B8A8_SRGB})
        for (const auto& f : formats)
            if (f.format == wanted && f.colorSpace == VK_COLOR_SPACE_SRGB_NONLINEAR_KHR) return f;
    throw Error("the window surface offers no 8-bit sRGB format");
}
} // namespace

Swapchain::Swapchain(const Context& context, VkSurfaceKHR surface, VkExtent2D extent, VkPresentModeKHR presentMode)
    : context_(context), surface_(surface), wantedMode_(presentMode) {
    VkBool32 supported = VK_FALSE;
    WRINKLE_VK(vkGetPhysicalDeviceSurfaceSupportKHR(context.physicalDevice(), context.queueFamily(), surface,
                                                    &supported));
    if (!supported) throw Error(context.deviceName() + " cannot present to this window");
    VkDevice device = context.device();
    VkCommandPoolCreateInfo poolInfo{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
    poolInfo.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
    poolInfo.queueFamilyIndex = context.queueFamily();
    VkCommandPool pool = VK_NULL_HANDLE;
    WRINKLE_VK(vkCreateCommandPool(device, &poolInfo, nullptr, &pool));
    pool_ = Handle<VkCommandPool>(pool, [device](VkCommandPool p) { vkDestroyCommandPool(device, p, nullptr); });
    for (Frame& frame : frames_) {
        VkCommandBufferAllocateInfo alloc{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
        alloc.commandPool = pool;
        alloc.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
        alloc.commandBufferCount = 1;
        WRINKLE_VK(vkAllocateCommandBuffers(device, &alloc, &frame.commands));
        VkFenceCreateInfo fenceInfo{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
        fenceInfo.flags = VK_FENCE_CREATE_SIGNALED_BIT;
        VkFence fence = VK_NULL_HANDLE;
        WRINKLE_VK(vkCreateFence(device, &fenceInfo, nullptr, &fence));
        frame.done = Handle<VkFence>(fence, [device](VkFence f) { vkDestroyFence(device, f, nullptr); });
        frame.imageReady = makeSemaphore(device);
    }
    create(extent);
}

Swapchain::~Swapchain() {
    vkDeviceWaitIdle(context_.device());
    destroySwapchain();
    vkDestroySurfaceKHR(context_.instance(), surface_, nullptr);
}

void Swapchain::destroySwapchain() {
    views_.clear();
    renderDone_.clear();
    if (swapchain_ != VK_NULL_HANDLE) vkDestroySwapchainKHR(context_.device(), swapchain_, nullptr);
    swapchain_ = VK_NULL_HANDLE;
}

void Swapchain::create(VkExtent2D wanted) {
    VkPhysicalDevice gpu = context_.physicalDevice();
    VkSurfaceCapabilitiesKHR caps{};
    WRINKLE_VK(vkGetPhysicalDeviceSurfaceCapabilitiesKHR(gpu, surface_, &caps));
    uint32_t count = 0;
    WRINKLE_VK(vkGetPhysicalDeviceSurfaceFormatsKHR(gpu, surface_, &count, nullptr));
    std::vector<VkSurfaceFormatKHR> formats(count);
    WRINKLE_VK(vkGetPhysicalDeviceSurfaceFormatsKHR(gpu, surface_, &count, formats.data()));
    VkSurfaceFormatKHR format = chooseFormat(formats);
    WRINKLE_VK(vkGetPhysicalDeviceSurfacePresentModesKHR(gpu, surface_, &count, nullptr));
    std::vector<VkPresentModeKHR> modes(count);
    WRINKLE_VK(vkGetPhysicalDeviceSurfacePresentModesKHR(gpu, surface_, &count, modes.data()));
    presentMode_ = std::find(modes.begin(), modes.end(), wantedMode_) != modes.end() ? wantedMode_
                                                                                     : VK_PRESENT_MODE_FIFO_KHR;
    VkExtent2D extent = caps.currentExtent.width != UINT32_MAX ? caps.currentExtent : wanted;
    extent.width = std::clamp(extent.width, caps.minImageExtent.width, caps.maxImageExtent.width);
    extent.height = std::clamp(extent.height, caps.minImageExtent.height, caps.maxImageExtent.height);
    uint32_t imageCount = caps.minImageCount + 1;
    if (caps.maxImageCount != 0) imageCount = std::min(imageCount, caps.maxImageCount);

    VkSwapchainKHR old = swapchain_;
    VkSwapchainCreateInfoKHR info{VK_STRUCTURE_TYPE_SWAPCHAIN_CREATE_INFO_KHR};
    info.surface = surface_;
    info.minImageCount = imageCount;
    info.imageFormat = format.format;
    info.imageColorSpace = format.colorSpace;
    info.imageExtent = extent;
    info.imageArrayLayers = 1;
    // Screenshots copy the presented image: only where the surface allows TRANSFER_SRC (not every one does).
    canScreenshot_ = (caps.supportedUsageFlags & VK_IMAGE_USAGE_TRANSFER_SRC_BIT) != 0;
    info.imageUsage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | (canScreenshot_ ? VK_IMAGE_USAGE_TRANSFER_SRC_BIT : 0);
    info.imageSharingMode = VK_SHARING_MODE_EXCLUSIVE;
    info.preTransform = caps.currentTransform;
    info.compositeAlpha = VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR;
    info.presentMode = presentMode_;
    info.clipped = VK_TRUE;
    info.oldSwapchain = old;
    VkSwapchainKHR created = VK_NULL_HANDLE;
    WRINKLE_VK(vkCreateSwapchainKHR(context_.device(), &info, nullptr, &created));
    destroySwapchain(); // the old one, now retired
    swapchain_ = created;
    format_ = format.format;
    extent_ = extent;

    WRINKLE_VK(vkGetSwapchainImagesKHR(context_.device(), swapchain_, &count, nullptr));
    images_.resize(count);
    WRINKLE_VK(vkGetSwapchainImagesKHR(context_.device(), swapchain_, &count, images_.data()));
    VkDevice device = context_.device();
    for (VkImage image : images_) {
        VkImageViewCreateInfo viewInfo{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
        viewInfo.image = image;
        viewInfo.viewType = VK_IMAGE_VIEW_TYPE_2D;
        viewInfo.format = format_;
        viewInfo.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
        VkImageView view = VK_NULL_HANDLE;
        WRINKLE_VK(vkCreateImageView(device, &viewInfo, nullptr, &view));
        views_.emplace_back(view, [device](VkImageView v) { vkDestroyImageView(device, v, nullptr); });
        renderDone_.push_back(makeSemaphore(device));
    }
    for (Frame& frame : frames_)
        frame.depth = Image(context_, {extent.width, extent.height, 1, kDepthFormat,
                                       VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT, VK_SAMPLE_COUNT_1_BIT,
                                       VK_IMAGE_ASPECT_DEPTH_BIT});
    screenshotBuffer_ = Buffer(context_, VkDeviceSize(extent.width) * extent.height * 4, VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                               VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT);
    if (old != VK_NULL_HANDLE) ++recreations_;
}

bool Swapchain::drawFrame(VkExtent2D extent, const float clear[4], const Passes& passes, Image8* screenshot) {
    if (extent.width == 0 || extent.height == 0) return false; // minimised: nothing to draw into
    if (extent.width != extent_.width || extent.height != extent_.height) {
        vkDeviceWaitIdle(context_.device());
        create(extent);
        return false;
    }
    if (screenshot != nullptr && !canScreenshot_)
        throw Error("this window's surface does not allow copying its images (no TRANSFER_SRC usage): "
                    "no screenshot can be taken on " + context_.deviceName());
    Frame& frame = frames_[frameIndex_];
    std::optional<uint32_t> imageIndex = acquire(frame, extent);
    if (!imageIndex) return false;

    // From here on the image is acquired and imageReady will be signalled: whatever happens, this frame is
    // submitted and presented, or the next acquire would wait on a fence or semaphore nothing signals.
    std::exception_ptr failure;
    try {
        record(frame, *imageIndex, clear, passes, screenshot != nullptr);
    } catch (...) {
        failure = std::current_exception();
        record(frame, *imageIndex, clear, Passes{}, false); // the clear alone: a valid frame with nothing drawn
    }
    VkResult presented = submitAndPresent(frame, *imageIndex);
    frameIndex_ = (frameIndex_ + 1) % kFramesInFlight;
    if (failure) {
        if (presented == VK_ERROR_OUT_OF_DATE_KHR || presented == VK_SUBOPTIMAL_KHR) {
            vkDeviceWaitIdle(context_.device());
            create(extent);
        }
        std::rethrow_exception(failure);
    }
    if (screenshot != nullptr) readScreenshot(frame, *screenshot);
    if (presented == VK_ERROR_OUT_OF_DATE_KHR || presented == VK_SUBOPTIMAL_KHR) {
        vkDeviceWaitIdle(context_.device());
        create(extent);
        return screenshot != nullptr;
    }
    WRINKLE_VK(presented);
    return true;
}

std::optional<uint32_t> Swapchain::acquire(Frame& frame, VkExtent2D extent) {
    VkDevice device = context_.device();
    VkFence fence = frame.done.get();
    WRINKLE_VK(vkWaitForFences(device, 1, &fence, VK_TRUE, UINT64_MAX)); // the slot's last frame is done
    uint32_t imageIndex = 0;
    VkResult acquired = vkAcquireNextImageKHR(device, swapchain_, UINT64_MAX, frame.imageReady, VK_NULL_HANDLE,
                                              &imageIndex);
    if (acquired == VK_ERROR_OUT_OF_DATE_KHR) {
        vkDeviceWaitIdle(device);
        create(extent);
        return std::nullopt;
    }
    if (acquired != VK_SUBOPTIMAL_KHR) WRINKLE_VK(acquired);
    return imageIndex; // the fence is reset only just before the submit that signals it again
}

void Swapchain::record(Frame& frame, uint32_t imageIndex, const float clear[4], const Passes& passes,
                       bool screenshot) {
    VkCommandBuffer cmd = frame.commands;
    WRINKLE_VK(vkResetCommandBuffer(cmd, 0));
    VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    WRINKLE_VK(vkBeginCommandBuffer(cmd, &begin));
    bool rendering = false;
    try {
        auto slot = uint32_t(&frame - frames_);
        if (passes.beforeRendering) passes.beforeRendering(cmd, slot);
        beginAttachments(cmd, frame, imageIndex, clear);
        rendering = true;
        recordPasses(cmd, slot, imageIndex, passes, screenshot, rendering);
        WRINKLE_VK(vkEndCommandBuffer(cmd));
    } catch (...) {
        if (rendering) vkCmdEndRendering(cmd);
        vkEndCommandBuffer(cmd); // leave it executable-or-invalid, never recording: the caller records anew
        throw;
    }
}

// The scene pass (begun by the caller), the screenshot copy where the overlay stays out of it, the overlay
// pass, the copy where it goes in, and the image handed to presentation. `rendering` says whether a
// rendering is open, for the caller to close should a pass throw.
void Swapchain::recordPasses(VkCommandBuffer cmd, uint32_t slot, uint32_t imageIndex, const Passes& passes,
                             bool screenshot, bool& rendering) {
    VkImage image = images_[imageIndex];
    if (passes.scene) passes.scene(cmd, slot);
    vkCmdEndRendering(cmd);
    rendering = false;
    if (passes.afterScene) passes.afterScene(cmd, slot);
    bool copyBeforeOverlay = screenshot && (!passes.overlay || !passes.overlayInScreenshot);
    if (copyBeforeOverlay) recordScreenshotCopy(cmd, image);
    bool lastWasCopy = copyBeforeOverlay;
    if (passes.overlay) {
        beginOverlay(cmd, imageIndex, copyBeforeOverlay);
        rendering = true;
        passes.overlay(cmd, slot);
        vkCmdEndRendering(cmd);
        rendering = false;
        lastWasCopy = screenshot && passes.overlayInScreenshot;
        if (lastWasCopy) recordScreenshotCopy(cmd, image);
    }
    imageBarrier(cmd, image, VK_IMAGE_ASPECT_COLOR_BIT,
                 {lastWasCopy ? VK_PIPELINE_STAGE_2_COPY_BIT : VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                  VK_PIPELINE_STAGE_2_NONE,
                  lastWasCopy ? VK_ACCESS_2_NONE : VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, // a copy only read it
                  VK_ACCESS_2_NONE,
                  lastWasCopy ? VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL : VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                  VK_IMAGE_LAYOUT_PRESENT_SRC_KHR});
}

void Swapchain::beginAttachments(VkCommandBuffer cmd, const Frame& frame, uint32_t imageIndex,
                                 const float clear[4]) const {
    imageBarrier(cmd, images_[imageIndex], VK_IMAGE_ASPECT_COLOR_BIT,
                 {VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                  VK_ACCESS_2_NONE, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                  VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL});
    imageBarrier(cmd, frame.depth.get(), VK_IMAGE_ASPECT_DEPTH_BIT,
                 {VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT,
                  VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT,
                  VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT,
                  VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT,
                  VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL});

    VkRenderingAttachmentInfo color{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    color.imageView = views_[imageIndex];
    color.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    color.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
    color.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    std::memcpy(color.clearValue.color.float32, clear, 4 * sizeof(float));
    VkRenderingAttachmentInfo depth{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    depth.imageView = frame.depth.view();
    depth.imageLayout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
    depth.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
    depth.storeOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
    depth.clearValue.depthStencil = {1.0f, 0};
    VkRenderingInfo rendering{VK_STRUCTURE_TYPE_RENDERING_INFO};
    rendering.renderArea = {{0, 0}, extent_};
    rendering.layerCount = 1;
    rendering.colorAttachmentCount = 1;
    rendering.pColorAttachments = &color;
    rendering.pDepthAttachment = &depth;
    vkCmdBeginRendering(cmd, &rendering);
    setFullViewport(cmd);
}

void Swapchain::beginOverlay(VkCommandBuffer cmd, uint32_t imageIndex, bool afterCopy) const {
    // The overlay loads what the scene pass wrote (or what the screenshot copy read) and draws over it.
    imageBarrier(cmd, images_[imageIndex], VK_IMAGE_ASPECT_COLOR_BIT,
                 {afterCopy ? VK_PIPELINE_STAGE_2_COPY_BIT : VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                  VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                  afterCopy ? VK_ACCESS_2_NONE : VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
                  VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
                  afterCopy ? VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL : VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                  VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL});
    VkRenderingAttachmentInfo color{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    color.imageView = views_[imageIndex];
    color.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    color.loadOp = VK_ATTACHMENT_LOAD_OP_LOAD;
    color.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    VkRenderingInfo rendering{VK_STRUCTURE_TYPE_RENDERING_INFO};
    rendering.renderArea = {{0, 0}, extent_};
    rendering.layerCount = 1;
    rendering.colorAttachmentCount = 1;
    rendering.pColorAttachments = &color;
    vkCmdBeginRendering(cmd, &rendering);
    setFullViewport(cmd);
}

void Swapchain::setFullViewport(VkCommandBuffer cmd) const {
    VkViewport viewport{0.0f, 0.0f, float(extent_.width), float(extent_.height), 0.0f, 1.0f};
    VkRect2D scissor{{0, 0}, extent_};
    vkCmdSetViewport(cmd, 0, 1, &viewport);
    vkCmdSetScissor(cmd, 0, 1, &scissor);
}

void Swapchain::recordScreenshotCopy(VkCommandBuffer cmd, VkImage image) const {
    imageBarrier(cmd, image, VK_IMAGE_ASPECT_COLOR_BIT,
                 {VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, VK_PIPELINE_STAGE_2_COPY_BIT,
                  VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, VK_ACCESS_2_TRANSFER_READ_BIT,
                  VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL});
    VkBufferImageCopy region{};
    region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    region.imageExtent = {extent_.width, extent_.height, 1};
    vkCmdCopyImageToBuffer(cmd, image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, screenshotBuffer_.get(), 1, &region);
    bufferToHostBarrier(cmd, screenshotBuffer_.get()); // the CPU reads it after the fence
}

VkResult Swapchain::submitAndPresent(Frame& frame, uint32_t imageIndex) {
    VkFence fence = frame.done.get();
    WRINKLE_VK(vkResetFences(context_.device(), 1, &fence));
    VkSemaphoreSubmitInfo wait{VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO};
    wait.semaphore = frame.imageReady;
    wait.stageMask = VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT;
    VkSemaphoreSubmitInfo signal{VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO};
    signal.semaphore = renderDone_[imageIndex];
    signal.stageMask = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT;
    VkCommandBufferSubmitInfo cmdInfo{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
    cmdInfo.commandBuffer = frame.commands;
    VkSubmitInfo2 submit{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
    submit.waitSemaphoreInfoCount = 1;
    submit.pWaitSemaphoreInfos = &wait;
    submit.commandBufferInfoCount = 1;
    submit.pCommandBufferInfos = &cmdInfo;
    submit.signalSemaphoreInfoCount = 1;
    submit.pSignalSemaphoreInfos = &signal;
    WRINKLE_VK(vkQueueSubmit2(context_.queue(), 1, &submit, fence));

    VkSemaphore renderDone = renderDone_[imageIndex];
    VkPresentInfoKHR present{VK_STRUCTURE_TYPE_PRESENT_INFO_KHR};
    present.waitSemaphoreCount = 1;
    present.pWaitSemaphores = &renderDone;
    present.swapchainCount = 1;
    present.pSwapchains = &swapchain_;
    present.pImageIndices = &imageIndex;
    return vkQueuePresentKHR(context_.queue(), &present);
}

void Swapchain::readScreenshot(const Frame& frame, Image8& screenshot) const {
    VkFence fence = frame.done.get();
    WRINKLE_VK(vkWaitForFences(context_.device(), 1, &fence, VK_TRUE, UINT64_MAX));
    screenshotBuffer_.invalidate();
    screenshot = Image8(int(extent_.width), int(extent_.height), 4);
    std::memcpy(screenshot.pixels.data(), screenshotBuffer_.map(), screenshot.pixels.size());
    if (format_ == VK_FORMAT_B8G8R8A8_SRGB) // BGRA swapchains: keep R and B where a PNG expects them
        for (std::size_t i = 0; i < screenshot.pixels.size(); i += 4)
            std::swap(screenshot.pixels[i], screenshot.pixels[i + 2]);
}

} // namespace wrinkle::gpu
