#include "gpu/context.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "core/error.h"
#include "core/timings.h"
#include "gpu/check.h"
#include "gpu/driver_environment.h"

namespace wrinkle::gpu {

bool validationRequestedByEnvironment() {
    const char* value = std::getenv("WRINKLE_VALIDATION");
    return value != nullptr && std::strcmp(value, "") != 0 && std::strcmp(value, "0") != 0;
}

namespace {
constexpr const char* kValidationLayer = "VK_LAYER_KHRONOS_validation";

bool hasLayer(const char* name) {
    uint32_t count = 0;
    vkEnumerateInstanceLayerProperties(&count, nullptr);
    std::vector<VkLayerProperties> layers(count);
    vkEnumerateInstanceLayerProperties(&count, layers.data());
    for (const auto& layer : layers)
        if (std::strcmp(layer.layerName, name) == 0) return true;
    return false;
}
} // namespace

Context::Context(const ContextOptions& options) : printMessages_(options.printValidationMessages) {
    timings::Scope timed("device");
    try {
        createInstance(options);
        pickPhysicalDevice(options.deviceName);
        createDevice(options.presentation);
    } catch (...) {
        destroy(); // a throwing constructor runs no destructor: give back what was made so far
        throw;
    }
}

Context::~Context() { destroy(); }

void Context::destroy() noexcept {
    if (device_ != VK_NULL_HANDLE) {
        vkDeviceWaitIdle(device_);
        if (commandPool_ != VK_NULL_HANDLE) vkDestroyCommandPool(device_, commandPool_, nullptr);
        vkDestroyDevice(device_, nullptr);
    }
    if (messenger_ != VK_NULL_HANDLE) {
        auto destroyMessenger = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
            vkGetInstanceProcAddr(instance_, "vkDestroyDebugUtilsMessengerEXT"));
        if (destroyMessenger != nullptr) destroyMessenger(instance_, messenger_, nullptr);
    }
    if (instance_ != VK_NULL_HANDLE) vkDestroyInstance(instance_, nullptr);
    device_ = VK_NULL_HANDLE, commandPool_ = VK_NULL_HANDLE, messenger_ = VK_NULL_HANDLE;
    instance_ = VK_NULL_HANDLE;
}

std::vector<std::string> Context::validationMessages() const {
    std::lock_guard lock(messagesLock_);
    return messages_;
}

VKAPI_ATTR VkBool32 VKAPI_CALL Context::onMessage(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                                  VkDebugUtilsMessageTypeFlagsEXT,
                                                  const VkDebugUtilsMessengerCallbackDataEXT* data, void* self) {
    auto* context = static_cast<Context*>(self);
    const char* level = (severity & VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT) ? "error" : "warning";
    std::string text = std::string("validation ") + level + ": " + (data->pMessage ? data->pMessage : "");
    {
        std::lock_guard lock(context->messagesLock_);
        context->messages_.push_back(text);
    }
    context->messageCount_.fetch_add(1);
    if (context->printMessages_) std::fprintf(stderr, "wrinkle: %s\n", text.c_str());
    return VK_FALSE;
}

void Context::createInstance(const ContextOptions& options) {
    isolateDriverShaderCache(); // before the driver reads its environment
    uint32_t version = 0;
    if (vkEnumerateInstanceVersion(&version) != VK_SUCCESS || version < VK_API_VERSION_1_3)
        throw Error("the Vulkan loader is older than 1.3 (install libvulkan1 from Debian 12 or newer)");

    std::vector<const char*> extensions = options.instanceExtensions;
    std::vector<const char*> layers;
    if (options.validation) {
        if (!hasLayer(kValidationLayer))
            throw Error("validation requested but VK_LAYER_KHRONOS_validation is not installed "
                        "(apt-get install vulkan-validationlayers)");
        layers.push_back(kValidationLayer);
        extensions.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
        extensions.push_back(VK_EXT_VALIDATION_FEATURES_EXTENSION_NAME); // offered by the layer itself
    }

    VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
    app.pApplicationName = "wrinkle";
    app.apiVersion = VK_API_VERSION_1_3;

    VkDebugUtilsMessengerCreateInfoEXT messengerInfo{VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT};
    messengerInfo.messageSeverity =
        VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
    messengerInfo.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT |
                                VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                                VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT;
    messengerInfo.pfnUserCallback = &Context::onMessage;
    messengerInfo.pUserData = this;

    // Synchronization validation always rides with validation: a missing barrier is a bug like any other.
    VkValidationFeatureEnableEXT enables[] = {VK_VALIDATION_FEATURE_ENABLE_SYNCHRONIZATION_VALIDATION_EXT};
    VkValidationFeaturesEXT features{VK_STRUCTURE_TYPE_VALIDATION_FEATURES_EXT};
    features.enabledValidationFeatureCount = 1;
    features.pEnabledValidationFeatures = enables;
    features.pNext = &messengerInfo;

    VkInstanceCreateInfo info{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
    info.pApplicationInfo = &app;
    info.enabledExtensionCount = uint32_t(extensions.size());
    info.ppEnabledExtensionNames = extensions.data();
    info.enabledLayerCount = uint32_t(layers.size());
    info.ppEnabledLayerNames = layers.data();
    if (options.validation) info.pNext = &features; // the messenger also catches instance creation itself
    VkResult result = vkCreateInstance(&info, nullptr, &instance_);
    if (result == VK_ERROR_INCOMPATIBLE_DRIVER)
        throw Error("no Vulkan driver found (install mesa-vulkan-drivers for the lavapipe CPU driver)");
    WRINKLE_VK(result);

    if (options.validation) {
        auto create = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
            vkGetInstanceProcAddr(instance_, "vkCreateDebugUtilsMessengerEXT"));
        if (create == nullptr) throw Error("VK_EXT_debug_utils is missing although validation was enabled");
        WRINKLE_VK(create(instance_, &messengerInfo, nullptr, &messenger_));
    }
}

void Context::pickPhysicalDevice(const std::string& wanted) {
    uint32_t count = 0;
    WRINKLE_VK(vkEnumeratePhysicalDevices(instance_, &count, nullptr));
    std::vector<VkPhysicalDevice> devices(count);
    WRINKLE_VK(vkEnumeratePhysicalDevices(instance_, &count, devices.data()));
    if (devices.empty())
        throw Error("no Vulkan device found (install mesa-vulkan-drivers for the lavapipe CPU driver)");

    std::string names;
    int bestScore = -1;
    for (VkPhysicalDevice device : devices) {
        VkPhysicalDeviceProperties props{};
        vkGetPhysicalDeviceProperties(device, &props);
        names += std::string(names.empty() ? "" : ", ") + props.deviceName;
        if (props.apiVersion < VK_API_VERSION_1_3) continue;
        int score = 0;
        if (!wanted.empty()) {
            if (std::strstr(props.deviceName, wanted.c_str()) == nullptr) continue;
            score = 10;
        } else if (props.deviceType == VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU) {
            score = 3;
        } else if (props.deviceType == VK_PHYSICAL_DEVICE_TYPE_CPU) {
            score = 2; // lavapipe: the reference target
        } else {
            score = 1;
        }
        if (score > bestScore) {
            bestScore = score;
            physicalDevice_ = device;
            properties_ = props;
        }
    }
    if (physicalDevice_ == VK_NULL_HANDLE) {
        if (!wanted.empty()) throw Error("no Vulkan 1.3 device matches --device '" + wanted + "' (have: " + names + ")");
        throw Error("no Vulkan 1.3 device among: " + names + " (install mesa-vulkan-drivers for lavapipe)");
    }
    vkGetPhysicalDeviceMemoryProperties(physicalDevice_, &memoryProperties_);
}

void Context::createDevice(bool presentation) {
    uint32_t familyCount = 0;
    vkGetPhysicalDeviceQueueFamilyProperties(physicalDevice_, &familyCount, nullptr);
    std::vector<VkQueueFamilyProperties> families(familyCount);
    vkGetPhysicalDeviceQueueFamilyProperties(physicalDevice_, &familyCount, families.data());
    bool found = false;
    for (uint32_t i = 0; i < familyCount && !found; ++i) {
        if (families[i].queueFlags & VK_QUEUE_GRAPHICS_BIT) {
            queueFamily_ = i;
            found = true;
        }
    }
    if (!found) throw Error(std::string("device ") + properties_.deviceName + " has no graphics queue");

    VkPhysicalDeviceFeatures2 supported{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2};
    vkGetPhysicalDeviceFeatures2(physicalDevice_, &supported);

    VkPhysicalDeviceVulkan13Features features13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
    features13.dynamicRendering = VK_TRUE;
    features13.synchronization2 = VK_TRUE;
    // Required by Vulkan 1.3; glslang's SPIR-V 1.6 gives compute shaders LocalSizeId, which needs it.
    features13.maintenance4 = VK_TRUE;
    VkPhysicalDeviceFeatures2 features{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2};
    features.pNext = &features13;
    features.features.samplerAnisotropy = supported.features.samplerAnisotropy;
    features.features.pipelineStatisticsQuery = supported.features.pipelineStatisticsQuery;
    pipelineStatistics_ = supported.features.pipelineStatisticsQuery == VK_TRUE;

    float priority = 1.0f;
    VkDeviceQueueCreateInfo queueInfo{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
    queueInfo.queueFamilyIndex = queueFamily_;
    queueInfo.queueCount = 1;
    queueInfo.pQueuePriorities = &priority;

    std::vector<const char*> extensions;
    if (presentation) extensions.push_back(VK_KHR_SWAPCHAIN_EXTENSION_NAME);
    VkDeviceCreateInfo info{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO};
    info.pNext = &features;
    info.queueCreateInfoCount = 1;
    info.pQueueCreateInfos = &queueInfo;
    info.enabledExtensionCount = uint32_t(extensions.size());
    info.ppEnabledExtensionNames = extensions.data();
    WRINKLE_VK(vkCreateDevice(physicalDevice_, &info, nullptr, &device_));
    vkGetDeviceQueue(device_, queueFamily_, 0, &queue_);

    VkCommandPoolCreateInfo poolInfo{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
    poolInfo.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
    poolInfo.queueFamilyIndex = queueFamily_;
    WRINKLE_VK(vkCreateCommandPool(device_, &poolInfo, nullptr, &commandPool_));
}

uint32_t Context::memoryType(uint32_t typeBits, VkMemoryPropertyFlags required) const {
    for (uint32_t i = 0; i < memoryProperties_.memoryTypeCount; ++i)
        if ((typeBits & (1u << i)) && (memoryProperties_.memoryTypes[i].propertyFlags & required) == required)
            return i;
    throw Error("no Vulkan memory type with the required properties on " + deviceName());
}

void Context::submitAndWait(const std::function<void(VkCommandBuffer)>& record) const {
    VkCommandBufferAllocateInfo alloc{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
    alloc.commandPool = commandPool_;
    alloc.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
    alloc.commandBufferCount = 1;
    VkCommandBuffer cmd = VK_NULL_HANDLE;
    WRINKLE_VK(vkAllocateCommandBuffers(device_, &alloc, &cmd));
    Handle<VkCommandBuffer> owner(cmd, [this](VkCommandBuffer c) { vkFreeCommandBuffers(device_, commandPool_, 1, &c); });

    VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    WRINKLE_VK(vkBeginCommandBuffer(cmd, &begin));
    record(cmd);
    WRINKLE_VK(vkEndCommandBuffer(cmd));

    VkFenceCreateInfo fenceInfo{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
    VkFence fence = VK_NULL_HANDLE;
    WRINKLE_VK(vkCreateFence(device_, &fenceInfo, nullptr, &fence));
    Handle<VkFence> fenceOwner(fence, [this](VkFence f) { vkDestroyFence(device_, f, nullptr); });

    VkCommandBufferSubmitInfo cmdInfo{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
    cmdInfo.commandBuffer = cmd;
    VkSubmitInfo2 submit{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
    submit.commandBufferInfoCount = 1;
    submit.pCommandBufferInfos = &cmdInfo;
    WRINKLE_VK(vkQueueSubmit2(queue_, 1, &submit, fence));
    submissions_.fetch_add(1);
    WRINKLE_VK(vkWaitForFences(device_, 1, &fence, VK_TRUE, UINT64_MAX));
}

} // namespace wrinkle::gpu
