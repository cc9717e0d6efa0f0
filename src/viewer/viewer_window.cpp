#include "viewer/viewer_window.h"

#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>

#include "core/error.h"
#include "gpu/check.h"

namespace wrinkle::viewer {

namespace {
void initGlfwOnce() {
    static bool initialised = false;
    if (initialised) return;
    glfwSetErrorCallback([](int, const char* message) { std::fprintf(stderr, "wrinkle view: GLFW: %s\n", message); });
    if (glfwInit() != GLFW_TRUE)
        throw Error("cannot open a window: no display (is DISPLAY set? for headless runs use xvfb-run)");
    if (glfwVulkanSupported() != GLFW_TRUE) throw Error("GLFW finds no Vulkan loader for windows");
    initialised = true;
}
} // namespace

ViewerWindow::ViewerWindow(int width, int height, const std::string& title) {
    initGlfwOnce();
    glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
    glfwWindowHint(GLFW_RESIZABLE, GLFW_TRUE);
    window_ = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
    if (window_ == nullptr) throw Error("cannot create a " + std::to_string(width) + "x" + std::to_string(height) + " window");
    glfwSetWindowUserPointer(window_, this);
    glfwSetKeyCallback(window_, &ViewerWindow::onKey);
    glfwSetScrollCallback(window_, &ViewerWindow::onScroll);
    glfwSetCursorPosCallback(window_, &ViewerWindow::onCursor);
    glfwSetMouseButtonCallback(window_, &ViewerWindow::onMouseButton);
    glfwSetDropCallback(window_, &ViewerWindow::onDrop);
}

ViewerWindow::~ViewerWindow() {
    if (window_ != nullptr) glfwDestroyWindow(window_);
    glfwTerminate();
}

std::vector<const char*> ViewerWindow::requiredInstanceExtensions() {
    initGlfwOnce();
    uint32_t count = 0;
    const char** names = glfwGetRequiredInstanceExtensions(&count);
    if (names == nullptr) throw Error("GLFW cannot make Vulkan surfaces on this display");
    return {names, names + count};
}

VkSurfaceKHR ViewerWindow::createSurface(VkInstance instance) const {
    VkSurfaceKHR surface = VK_NULL_HANDLE;
    WRINKLE_VK(glfwCreateWindowSurface(instance, window_, nullptr, &surface));
    return surface;
}

FrameInput ViewerWindow::poll() {
    VkExtent2D size = framebufferSize();
    if (size.width == 0 || size.height == 0) glfwWaitEventsTimeout(0.1); // minimised: sleep, do not spin
    else glfwPollEvents();
    FrameInput input = std::move(pending_);
    pending_ = {};
    glfwGetCursorPos(window_, &input.cursorX, &input.cursorY);
    int width = 0, height = 0;
    glfwGetWindowSize(window_, &width, &height);
    input.windowWidth = width;
    input.leftDown = glfwGetMouseButton(window_, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS;
    return input;
}

bool ViewerWindow::shouldClose() const { return glfwWindowShouldClose(window_) == GLFW_TRUE; }
void ViewerWindow::requestClose() { glfwSetWindowShouldClose(window_, GLFW_TRUE); }

VkExtent2D ViewerWindow::framebufferSize() const {
    int w = 0, h = 0;
    glfwGetFramebufferSize(window_, &w, &h);
    return {uint32_t(std::max(w, 0)), uint32_t(std::max(h, 0))};
}

void ViewerWindow::resize(int width, int height) { glfwSetWindowSize(window_, width, height); }
void ViewerWindow::setTitle(const std::string& title) { glfwSetWindowTitle(window_, title.c_str()); }

float ViewerWindow::contentScale() const {
    float x = 1.0f, y = 1.0f;
    glfwGetWindowContentScale(window_, &x, &y);
    return std::max(x, y) > 0.0f ? std::max(x, y) : 1.0f;
}

void ViewerWindow::onKey(GLFWwindow* window, int key, int, int action, int) {
    auto* self = static_cast<ViewerWindow*>(glfwGetWindowUserPointer(window));
    if (action == GLFW_PRESS || action == GLFW_REPEAT) self->pending_.keysPressed.push_back(key);
}

void ViewerWindow::onScroll(GLFWwindow* window, double, double dy) {
    static_cast<ViewerWindow*>(glfwGetWindowUserPointer(window))->pending_.scroll += dy;
}

void ViewerWindow::onMouseButton(GLFWwindow* window, int button, int action, int) {
    auto* self = static_cast<ViewerWindow*>(glfwGetWindowUserPointer(window));
    if (button == GLFW_MOUSE_BUTTON_LEFT && action == GLFW_PRESS) self->pending_.leftPressed = true;
}

void ViewerWindow::onDrop(GLFWwindow* window, int count, const char** paths) {
    auto* self = static_cast<ViewerWindow*>(glfwGetWindowUserPointer(window));
    auto held = [window](int left, int right) {
        return glfwGetKey(window, left) == GLFW_PRESS || glfwGetKey(window, right) == GLFW_PRESS;
    };
    std::string role = held(GLFW_KEY_LEFT_SHIFT, GLFW_KEY_RIGHT_SHIFT)       ? "normal"
                       : held(GLFW_KEY_LEFT_CONTROL, GLFW_KEY_RIGHT_CONTROL) ? "height"
                                                                             : "";
    for (int i = 0; i < count; ++i) self->pending_.dropped.emplace_back(role, paths[i]);
}

void ViewerWindow::onCursor(GLFWwindow* window, double x, double y) {
    auto* self = static_cast<ViewerWindow*>(glfwGetWindowUserPointer(window));
    if (self->haveCursor_) {
        double dx = x - self->lastX_, dy = y - self->lastY_;
        if (glfwGetMouseButton(window, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS) {
            self->pending_.dragX += dx;
            self->pending_.dragY += dy;
        } else if (glfwGetMouseButton(window, GLFW_MOUSE_BUTTON_RIGHT) == GLFW_PRESS ||
                   glfwGetMouseButton(window, GLFW_MOUSE_BUTTON_MIDDLE) == GLFW_PRESS) {
            self->pending_.panX += dx;
            self->pending_.panY += dy;
        }
    }
    self->lastX_ = x, self->lastY_ = y, self->haveCursor_ = true;
}

} // namespace wrinkle::viewer
