// The viewer's on-screen UI (issue 18): a Dear ImGui context on the viewer's GLFW window (Debian's
// imgui_impl_glfw, built from the sources libimgui-dev ships) drawn by render::OverlayRenderer into the
// swapchain's overlay pass — after the screenshot copy, so the UI is in no screenshot unless asked for.
#pragma once

#include <memory>

#include <vulkan/vulkan.h>

#include "render/overlay_renderer.h"
#include "render/render_session.h"
#include "viewer/viewer_window.h"

struct ImGuiContext;

namespace wrinkle::viewer {

class UiOverlay {
  public:
    // `scale` > 0 overrides the window's content scale (--ui-scale); 0 follows the window.
    UiOverlay(ViewerWindow& window, render::RenderSession& session, VkFormat colorFormat, float scale = 0.0f);
    ~UiOverlay();
    UiOverlay(const UiOverlay&) = delete;
    UiOverlay& operator=(const UiOverlay&) = delete;

    // Starts a UI frame (after the window's events were polled); the panels are built between this and
    // endFrame(). Input the UI takes (a click on a panel, typing in a field) is not the camera's.
    void beginFrame();
    void endFrame();
    bool wantsMouse() const;
    bool wantsKeyboard() const;
    float scale() const { return scale_; }

    // Records the last endFrame()'s triangles into the overlay pass open on `cmd`.
    void record(VkCommandBuffer cmd, VkExtent2D extent, uint32_t frameSlot);

  private:
    void applyScale(float contentScale);

    ViewerWindow& window_;
    ImGuiContext* context_ = nullptr;
    std::unique_ptr<render::OverlayRenderer> renderer_;
    render::OverlayDrawData data_;
    float fixedScale_ = 0.0f;
    float atlasScale_ = 1.0f; // the content scale the font atlas was rasterised at
    float scale_ = 1.0f;
};

} // namespace wrinkle::viewer
