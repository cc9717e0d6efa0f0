// The viewer's GLFW window: created without an OpenGL context (Vulkan draws into it), its surface, and
// the input of one frame collected by callbacks. Only `wrinkle view` touches GLFW: headless paths never
// call glfwInit.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include <vulkan/vulkan.h>

struct GLFWwindow;

namespace wrinkle::viewer {

struct FrameInput {
    std::vector<int> keysPressed; // GLFW key codes pressed this frame
    double dragX = 0, dragY = 0;  // cursor motion with the left button held (pixels)
    double panX = 0, panY = 0;    // with the right or middle button held
    double scroll = 0;            // wheel steps
    // Where the cursor is, in window coordinates (not pixels: on a HiDPI screen they differ), and the
    // window's width in the same units; the left button's state now and whether it went down this frame.
    double cursorX = -1, cursorY = -1;
    double windowWidth = 0;
    bool leftDown = false, leftPressed = false;
    // Files dropped on the window: (role, path); the role from the keys held while dropping: Shift a
    // normal map, Ctrl a height map, else "" (a model by its extension, any other file a base colour).
    std::vector<std::pair<std::string, std::string>> dropped;
};

class ViewerWindow {
  public:
    ViewerWindow(int width, int height, const std::string& title);
    ~ViewerWindow();
    ViewerWindow(const ViewerWindow&) = delete;
    ViewerWindow& operator=(const ViewerWindow&) = delete;

    // The instance extensions GLFW needs for a surface on this platform.
    static std::vector<const char*> requiredInstanceExtensions();
    VkSurfaceKHR createSurface(VkInstance instance) const;

    // Processes window events; returns the input since the last call.
    FrameInput poll();
    bool shouldClose() const;
    void requestClose();
    VkExtent2D framebufferSize() const;
    void resize(int width, int height);
    void setTitle(const std::string& title);
    // The screen's content scale (HiDPI: 2 on a 200 % screen), the larger of its axes.
    float contentScale() const;
    GLFWwindow* handle() const { return window_; } // for the UI's GLFW backend

  private:
    static void onKey(GLFWwindow* window, int key, int scancode, int action, int mods);
    static void onScroll(GLFWwindow* window, double dx, double dy);
    static void onCursor(GLFWwindow* window, double x, double y);
    static void onMouseButton(GLFWwindow* window, int button, int action, int mods);
    static void onDrop(GLFWwindow* window, int count, const char** paths);

    GLFWwindow* window_ = nullptr;
    FrameInput pending_;
    double lastX_ = 0, lastY_ = 0;
    bool haveCursor_ = false;
};

} // namespace wrinkle::viewer
