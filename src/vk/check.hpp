// Vulkan error reporting that stays on in every build type.
//
// VK_CHECK(call) evaluates `call`; on any VkResult other than VK_SUCCESS it throws VulkanError
// naming the call, the result and the source location. The program's edge (src/app/main.cpp)
// turns it into a message and an exit code.
#pragma once

#include <stdexcept>
#include <string>

#include <vulkan/vulkan.h>

namespace lambert::vk {

const char* result_name(VkResult r);

class VulkanError : public std::runtime_error {
public:
    VulkanError(VkResult result, const std::string& what) : std::runtime_error(what), result_(result) {}
    VkResult result() const { return result_; }

private:
    VkResult result_;
};

// No usable Vulkan driver or device: a set-up problem of the machine, not a bug.
class NoDeviceError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

[[noreturn]] void throw_vk_error(VkResult r, const char* call, const char* file, int line);

}  // namespace lambert::vk

#define VK_CHECK(call)                                                                  \
    do {                                                                                \
        const VkResult lambert_vk_result_ = (call);                                     \
        if (lambert_vk_result_ != VK_SUCCESS)                                           \
            ::lambert::vk::throw_vk_error(lambert_vk_result_, #call, __FILE__, __LINE__); \
    } while (0)
