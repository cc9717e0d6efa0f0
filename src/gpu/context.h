// The Vulkan 1.3 instance, device and queue every render target and pipeline is made from.
#pragma once

#include <atomic>
#include <functional>
#include <mutex>
#include <string>
#include <vector>

#include <vulkan/vulkan.h>

#include "gpu/handle.h"

namespace wrinkle::gpu {

struct ContextOptions {
    // VK_LAYER_KHRONOS_validation with synchronization validation, and a counting debug messenger
    bool validation = false;
    std::string deviceName;           // substring of the device name; empty: discrete GPU, else lavapipe
    std::vector<const char*> instanceExtensions; // e.g. the surface extensions GLFW asks for
    bool presentation = false;        // enable VK_KHR_swapchain on the device
    bool printValidationMessages = true;
};

// Validation is requested with --validation or the environment (WRINKLE_VALIDATION=1, as ctest sets it).
bool validationRequestedByEnvironment();

class Context {
  public:
    explicit Context(const ContextOptions& options);
    ~Context();
    Context(const Context&) = delete;
    Context& operator=(const Context&) = delete;

    VkInstance instance() const { return instance_; }
    VkPhysicalDevice physicalDevice() const { return physicalDevice_; }
    VkDevice device() const { return device_; }
    VkQueue queue() const { return queue_; }
    uint32_t queueFamily() const { return queueFamily_; }
    const VkPhysicalDeviceProperties& properties() const { return properties_; }
    std::string deviceName() const { return properties_.deviceName; }
    bool validationEnabled() const { return messenger_ != VK_NULL_HANDLE; }
    bool pipelineStatisticsEnabled() const { return pipelineStatistics_; }

    // Validation messages (warnings and errors) seen so far; tests require zero. The layer may call back
    // from any thread (lavapipe's queue thread included), so the list is read as a copy under its lock.
    int validationMessageCount() const { return messageCount_.load(); }
    std::vector<std::string> validationMessages() const;

    uint32_t memoryType(uint32_t typeBits, VkMemoryPropertyFlags required) const;

    // Records `record` into a fresh command buffer, submits it and waits for it to finish.
    void submitAndWait(const std::function<void(VkCommandBuffer)>& record) const;
    // How many submitAndWait calls this context has made (uploads are batched: the tests count them).
    int submissionCount() const { return submissions_.load(); }

  private:
    static VKAPI_ATTR VkBool32 VKAPI_CALL onMessage(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                                    VkDebugUtilsMessageTypeFlagsEXT types,
                                                    const VkDebugUtilsMessengerCallbackDataEXT* data, void* self);
    void createInstance(const ContextOptions& options);
    void pickPhysicalDevice(const std::string& wanted);
    void createDevice(bool presentation);
    void destroy() noexcept; // what the destructor does; also undoes a constructor that threw half-way

    VkInstance instance_ = VK_NULL_HANDLE;
    VkDebugUtilsMessengerEXT messenger_ = VK_NULL_HANDLE;
    VkPhysicalDevice physicalDevice_ = VK_NULL_HANDLE;
    VkDevice device_ = VK_NULL_HANDLE;
    VkQueue queue_ = VK_NULL_HANDLE;
    uint32_t queueFamily_ = 0;
    VkCommandPool commandPool_ = VK_NULL_HANDLE;
    VkPhysicalDeviceProperties properties_{};
    VkPhysicalDeviceMemoryProperties memoryProperties_{};
    std::atomic<int> messageCount_{0};
    mutable std::atomic<int> submissions_{0};
    mutable std::mutex messagesLock_;
    std::vector<std::string> messages_;
    bool printMessages_ = true;
    bool pipelineStatistics_ = false;
};

} // namespace wrinkle::gpu
