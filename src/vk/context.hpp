// Context: the Vulkan instance, the optional validation messenger, the chosen physical device,
// the logical device and its one graphics queue. Headless by default: no surface and no present
// support is required, and a CPU device (Mesa lavapipe) is accepted.
#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include <vulkan/vulkan.h>

#include "vk/driver_choice.hpp"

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
    // Let the loader open only the drivers that can offer the device the run will use
    // (vk/driver_choice.hpp: lavapipe's alone when that is known); false: every driver it finds.
    bool only_needed_drivers = true;
    // Instead of the choice, these manifests (then every driver when no device suits): for tests.
    std::optional<DriverChoice> drivers;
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
    // Prints a message line to stderr, or keeps it while held.
    void emit(const std::string& line);
    // Keeps the lines emitted from now on; release_held(true) prints them, release_held(false)
    // drops them and every count and id so far (an attempt given up: vk::Context's drivers).
    void hold();
    void release_held(bool keep);

private:
    mutable std::mutex mutex_;
    std::vector<std::string> ids_;
    bool holding_ = false;
    std::vector<std::string> held_;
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
    // Whether the device offers samplerAnisotropy (then enabled): anisotropic texture filtering.
    bool sampler_anisotropy() const { return sampler_anisotropy_; }

    bool validation_enabled() const { return messenger_ != VK_NULL_HANDLE; }
    // Validation messages so far (0 when validation is off).
    uint32_t message_count() const { return counter_->total(); }
    // Shared so that messages the layer emits while the device and instance are destroyed
    // (leaked objects) can still be read after the Context is gone.
    std::shared_ptr<const MessageCounter> message_counter() const { return counter_; }
    std::string validation_layer_version() const { return layer_version_; }
    // The driver manifests the loader was told to open (':'-separated; empty: all it found), and why.
    const std::string& driver_files() const { return driver_files_; }
    const std::string& driver_reason() const { return driver_reason_; }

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
    bool sampler_anisotropy_ = false;
    std::string layer_version_;
    std::string driver_files_, driver_reason_;
};

}  // namespace lambert::vk
