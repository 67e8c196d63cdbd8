// Context: the Vulkan instance, the optional validation messenger, the chosen physical device,
// the logical device and its one graphics queue. Headless by default: no surface and no present
// support is required, and a CPU device (Mesa lavapipe) is accepted.
#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include <vulkan/vulkan.h>

namespace lambert::vk {

struct ContextOptions {
    bool validation = false;  // Khronos validation layer with synchronization validation
    bool print_messages = true;  // echo validation messages to stderr
    std::vector<const char*> instance_extensions;  // e.g. the window system's surface extensions
    std::vector<const char*> device_extensions;    // e.g. VK_KHR_swapchain
    // Device choice: empty -> the first suitable device in the order discrete, integrated,
    // virtual, CPU; otherwise a case-sensitive substring of the device name. The environment
    // variable LAMBERT_DEVICE, when set, overrides an empty value.
    std::string device_name;
};

// Counts what the validation layer reported (warnings and errors); shared with the callback,
// which may run on any thread.
struct MessageCounter {
    static constexpr std::size_t kMaxIds = 64;  // ids kept; counting goes on past this

    std::atomic<uint32_t> warnings{0};
    std::atomic<uint32_t> errors{0};
    bool print = true;
    uint32_t total() const { return warnings.load() + errors.load(); }

    // Called by the messenger for each message: its pMessageIdName (e.g. "SYNC-HAZARD-WRITE-AFTER-WRITE"
    // or a "VUID-..."), or "" when the layer gave none.
    void record_id(const char* id);
    // The ids of the first kMaxIds messages, in the order they came.
    std::vector<std::string> ids() const;

private:
    mutable std::mutex mutex_;
    std::vector<std::string> ids_;
};

class Context {
public:
    // Throws NoDeviceError when there is no driver or no suitable device (with the reasons),
    // VulkanError for any other failure.
    explicit Context(const ContextOptions& options);
    ~Context();
    Context(const Context&) = delete;
    Context& operator=(const Context&) = delete;

    VkInstance instance() const { return instance_; }
    VkPhysicalDevice physical_device() const { return physical_; }
    VkDevice device() const { return device_; }
    VkQueue queue() const { return queue_; }
    uint32_t queue_family() const { return queue_family_; }
    const VkPhysicalDeviceProperties& properties() const { return properties_; }
    const VkPhysicalDeviceMemoryProperties& memory_properties() const { return memory_; }

    bool validation_enabled() const { return messenger_ != VK_NULL_HANDLE; }
    // Validation messages so far (0 when validation is off).
    uint32_t message_count() const { return counter_->total(); }
    // Shared so that messages the layer emits while the device and instance are destroyed
    // (leaked objects) can still be read after the Context is gone.
    std::shared_ptr<const MessageCounter> message_counter() const { return counter_; }
    std::string validation_layer_version() const { return layer_version_; }

private:
    void create_instance(const ContextOptions& options);
    void pick_device(const ContextOptions& options);
    void create_device(const ContextOptions& options);
    void release();

    std::shared_ptr<MessageCounter> counter_;
    VkInstance instance_ = VK_NULL_HANDLE;
    VkDebugUtilsMessengerEXT messenger_ = VK_NULL_HANDLE;
    VkPhysicalDevice physical_ = VK_NULL_HANDLE;
    VkDevice device_ = VK_NULL_HANDLE;
    VkQueue queue_ = VK_NULL_HANDLE;
    uint32_t queue_family_ = 0;
    VkPhysicalDeviceProperties properties_{};
    VkPhysicalDeviceMemoryProperties memory_{};
    std::string layer_version_;
};

}  // namespace lambert::vk
