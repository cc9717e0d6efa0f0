// Vulkan error checks that stay in every build type: a failed call names its VkResult and file:line.
#pragma once

#include <string>

#include <vulkan/vulkan.h>

namespace wrinkle::gpu {

const char* resultName(VkResult result);
[[noreturn]] void throwVkError(VkResult result, const char* call, const char* file, int line);

} // namespace wrinkle::gpu

#define WRINKLE_VK(call)                                                                                   \
    do {                                                                                                   \
        VkResult wrinkle_vk_result_ = (call);                                                              \
        if (wrinkle_vk_result_ != VK_SUCCESS)                                                              \
            ::wrinkle::gpu::throwVkError(wrinkle_vk_result_, #call, __FILE__, __LINE__);                   \
    } while (false)
