#include "gpu/check.h"

#include "core/error.h"

namespace wrinkle::gpu {

const char* resultName(VkResult result) {
    switch (result) {
#define WRINKLE_CASE(name)                                                                                 \
    case name:                                                                                             \
        return #name;
        WRINKLE_CASE(VK_SUCCESS)
        WRINKLE_CASE(VK_NOT_READY)
        WRINKLE_CASE(VK_TIMEOUT)
        WRINKLE_CASE(VK_INCOMPLETE)
        WRINKLE_CASE(VK_SUBOPTIMAL_KHR)
        WRINKLE_CASE(VK_ERROR_OUT_OF_HOST_MEMORY)
        WRINKLE_CASE(VK_ERROR_OUT_OF_DEVICE_MEMORY)
        WRINKLE_CASE(VK_ERROR_INITIALIZATION_FAILED)
        WRINKLE_CASE(VK_ERROR_DEVICE_LOST)
        WRINKLE_CASE(VK_ERROR_MEMORY_MAP_FAILED)
        WRINKLE_CASE(VK_ERROR_LAYER_NOT_PRESENT)
        WRINKLE_CASE(VK_ERROR_EXTENSION_NOT_PRESENT)
        WRINKLE_CASE(VK_ERROR_FEATURE_NOT_PRESENT)
        WRINKLE_CASE(VK_ERROR_INCOMPATIBLE_DRIVER)
        WRINKLE_CASE(VK_ERROR_TOO_MANY_OBJECTS)
        WRINKLE_CASE(VK_ERROR_FORMAT_NOT_SUPPORTED)
        WRINKLE_CASE(VK_ERROR_FRAGMENTED_POOL)
        WRINKLE_CASE(VK_ERROR_OUT_OF_POOL_MEMORY)
        WRINKLE_CASE(VK_ERROR_SURFACE_LOST_KHR)
        WRINKLE_CASE(VK_ERROR_NATIVE_WINDOW_IN_USE_KHR)
        WRINKLE_CASE(VK_ERROR_OUT_OF_DATE_KHR)
#undef WRINKLE_CASE
    default:
        return "VK_ERROR_(unknown)";
    }
}

void throwVkError(VkResult result, const char* call, const char* file, int line) {
    throw Error(std::string("Vulkan call failed with ") + resultName(result) + " at " + file + ":" +
                std::to_string(line) + ": " + call);
}

} // namespace wrinkle::gpu
