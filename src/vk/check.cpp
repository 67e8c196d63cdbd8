#include "vk/check.hpp"

#include <filesystem>

namespace lambert::vk {

const char* result_name(VkResult r) {
    switch (r) {
#define LAMBERT_CASE(x) case x: return #x;
        LAMBERT_CASE(VK_SUCCESS)
        LAMBERT_CASE(VK_NOT_READY)
        LAMBERT_CASE(VK_TIMEOUT)
        LAMBERT_CASE(VK_EVENT_SET)
        LAMBERT_CASE(VK_EVENT_RESET)
        LAMBERT_CASE(VK_INCOMPLETE)
        LAMBERT_CASE(VK_ERROR_OUT_OF_HOST_MEMORY)
        LAMBERT_CASE(VK_ERROR_OUT_OF_DEVICE_MEMORY)
        LAMBERT_CASE(VK_ERROR_INITIALIZATION_FAILED)
        LAMBERT_CASE(VK_ERROR_DEVICE_LOST)
        LAMBERT_CASE(VK_ERROR_MEMORY_MAP_FAILED)
        LAMBERT_CASE(VK_ERROR_LAYER_NOT_PRESENT)
        LAMBERT_CASE(VK_ERROR_EXTENSION_NOT_PRESENT)
        LAMBERT_CASE(VK_ERROR_FEATURE_NOT_PRESENT)
        LAMBERT_CASE(VK_ERROR_INCOMPATIBLE_DRIVER)
        LAMBERT_CASE(VK_ERROR_TOO_MANY_OBJECTS)
        LAMBERT_CASE(VK_ERROR_FORMAT_NOT_SUPPORTED)
        LAMBERT_CASE(VK_ERROR_FRAGMENTED_POOL)
        LAMBERT_CASE(VK_ERROR_UNKNOWN)
        LAMBERT_CASE(VK_ERROR_OUT_OF_POOL_MEMORY)
        LAMBERT_CASE(VK_ERROR_SURFACE_LOST_KHR)
        LAMBERT_CASE(VK_ERROR_NATIVE_WINDOW_IN_USE_KHR)
        LAMBERT_CASE(VK_SUBOPTIMAL_KHR)
        LAMBERT_CASE(VK_ERROR_OUT_OF_DATE_KHR)
#undef LAMBERT_CASE
        default: return "VkResult(unknown)";
    }
}

void throw_vk_error(VkResult r, const char* call, const char* file, int line) {
    throw VulkanError(r, std::string(call) + " failed with " + result_name(r) + " (" +
                             std::filesystem::path(file).filename().string() + ":" + std::to_string(line) + ")");
}

}  // namespace lambert::vk
