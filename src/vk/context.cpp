#include "vk/context.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "vk/check.hpp"
#include "vk/driver_choice.hpp"

namespace lambert::vk {
namespace {

constexpr const char* kValidationLayer = "VK_LAYER_KHRONOS_validation";

VKAPI_ATTR VkBool32 VKAPI_CALL on_message(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                          VkDebugUtilsMessageTypeFlagsEXT,
                                          const VkDebugUtilsMessengerCallbackDataEXT* data, void* user) {
    auto* counter = static_cast<MessageCounter*>(user);
    const bool error = (severity & VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT) != 0;
    (error ? counter->errors : counter->warnings).fetch_add(1);
    counter->record_id(data && data->pMessageIdName ? data->pMessageIdName : "");
    if (counter->print)
        counter->emit(std::string("lambert: validation ") + (error ? "error" : "warning") + ": " +
                      (data && data->pMessage ? data->pMessage : "(no message)"));
    return VK_FALSE;
}

VkDebugUtilsMessengerCreateInfoEXT messenger_info(MessageCounter* counter) {
    VkDebugUtilsMessengerCreateInfoEXT info{VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT};
    info.messageSeverity =
        VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
    info.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                       VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT;
    info.pfnUserCallback = on_message;
    info.pUserData = counter;
    return info;
}

bool has_extension(const std::vector<VkExtensionProperties>& list, const char* name) {
    return std::any_of(list.begin(), list.end(),
                       [&](const VkExtensionProperties& e) { return std::strcmp(e.extensionName, name) == 0; });
}

std::string version_string(uint32_t v) {
    return std::to_string(VK_API_VERSION_MAJOR(v)) + "." + std::to_string(VK_API_VERSION_MINOR(v)) + "." +
           std::to_string(VK_API_VERSION_PATCH(v));
}

// The device asked for: the option, else LAMBERT_DEVICE, else "" (any).
std::string wanted_device(const ContextOptions& options) {
    if (!options.device_name.empty()) return options.device_name;
    const char* env = std::getenv("LAMBERT_DEVICE");
    return env ? env : "";
}

int type_rank(VkPhysicalDeviceType t) {
    switch (t) {
        case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU: return 0;
        case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU: return 1;
        case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU: return 2;
        case VK_PHYSICAL_DEVICE_TYPE_CPU: return 3;
        default: return 4;
    }
}

}  // namespace

void MessageCounter::record_id(const char* id) {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (ids_.size() < kMaxIds) ids_.emplace_back(id);
}

std::vector<std::string> MessageCounter::ids() const {
    const std::lock_guard<std::mutex> lock(mutex_);
    return ids_;
}

void MessageCounter::emit(const std::string& line) {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (holding_) held_.push_back(line);
    else std::fprintf(stderr, "%s\n", line.c_str());
}

void MessageCounter::hold() {
    const std::lock_guard<std::mutex> lock(mutex_);
    holding_ = true;
}

void MessageCounter::release_held(bool keep) {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (!holding_) return;
    holding_ = false;
    if (keep)
        for (const std::string& line : held_) std::fprintf(stderr, "%s\n", line.c_str());
    else {
        warnings = 0;
        errors = 0;
        ids_.clear();
    }
    held_.clear();
}

Context::Context(const ContextOptions& options) : counter_(std::make_shared<MessageCounter>()) {
    counter_->print = options.print_messages;
    try {
        // Only the drivers the run can use (vk/driver_choice.hpp); when they offer no suitable
        // device after all, every driver the loader finds, as without the choice.
        const DriverChoice drivers = options.drivers            ? *options.drivers
                                     : options.only_needed_drivers ? choose_drivers(probe_driver_environment(wanted_device(options)))
                                                                   : DriverChoice{"", "every driver: asked for"};
        // The messages of an attempt that is given up (e.g. the loader's about a manifest it
        // could not open) are dropped with it.
        bool chosen = !drivers.files.empty();
        if (chosen) counter_->hold();
        try {
            {
                const ScopedDriverFiles scope(drivers.files);
                create_instance(options);
            }
            pick_device(options);
            if (chosen) counter_->release_held(true);
        } catch (const NoDeviceError&) {
            if (!chosen) throw;
            release();
            counter_->release_held(false);
            physical_ = VK_NULL_HANDLE;
            chosen = false;
            create_instance(options);
            pick_device(options);
        }
        driver_files_ = chosen ? drivers.files : std::string();
        driver_reason_ = chosen ? drivers.reason : drivers.files.empty() ? drivers.reason
                                                                          : "every driver: lavapipe alone offered no suitable device";
        create_device(options);
    } catch (...) {
        counter_->release_held(true);  // an error of the chosen drivers' attempt: its messages are shown
        release();  // the destructor does not run for a constructor that throws
        throw;
    }
}

Context::~Context() { release(); }

void Context::release() {
    if (device_) vkDestroyDevice(device_, nullptr);
    device_ = VK_NULL_HANDLE;
    if (messenger_) {
        auto destroy = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
            vkGetInstanceProcAddr(instance_, "vkDestroyDebugUtilsMessengerEXT"));
        if (destroy) destroy(instance_, messenger_, nullptr);
    }
    messenger_ = VK_NULL_HANDLE;
    if (instance_) vkDestroyInstance(instance_, nullptr);
    instance_ = VK_NULL_HANDLE;
}

void Context::create_instance(const ContextOptions& options) {
    std::vector<const char*> extensions = options.instance_extensions;
    std::vector<const char*> layers;

    VkValidationFeaturesEXT features{VK_STRUCTURE_TYPE_VALIDATION_FEATURES_EXT};
    const VkValidationFeatureEnableEXT enables[] = {VK_VALIDATION_FEATURE_ENABLE_SYNCHRONIZATION_VALIDATION_EXT};
    VkDebugUtilsMessengerCreateInfoEXT debug = messenger_info(counter_.get());

    if (options.validation) {
        uint32_t n = 0;
        vkEnumerateInstanceLayerProperties(&n, nullptr);
        std::vector<VkLayerProperties> available(n);
        vkEnumerateInstanceLayerProperties(&n, available.data());
        auto it = std::find_if(available.begin(), available.end(),
                               [](const VkLayerProperties& l) { return std::strcmp(l.layerName, kValidationLayer) == 0; });
        if (it == available.end())
            throw NoDeviceError(std::string("validation requested but ") + kValidationLayer +
                                " is not installed (Debian package vulkan-validationlayers)");
        layer_version_ = version_string(it->specVersion) + " (implementation " + std::to_string(it->implementationVersion) + ")";
        layers.push_back(kValidationLayer);
        extensions.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
        extensions.push_back(VK_EXT_VALIDATION_FEATURES_EXTENSION_NAME);
        features.enabledValidationFeatureCount = 1;
        features.pEnabledValidationFeatures = enables;
        debug.pNext = &features;
    }

    VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
    app.pApplicationName = "lambert";
    app.pEngineName = "lambert";
    app.apiVersion = VK_API_VERSION_1_3;

    VkInstanceCreateInfo info{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
    info.pNext = options.validation ? &debug : nullptr;  // also catches create/destroy messages
    info.pApplicationInfo = &app;
    info.enabledLayerCount = static_cast<uint32_t>(layers.size());
    info.ppEnabledLayerNames = layers.data();
    info.enabledExtensionCount = static_cast<uint32_t>(extensions.size());
    info.ppEnabledExtensionNames = extensions.data();

    const VkResult r = vkCreateInstance(&info, nullptr, &instance_);
    if (r == VK_ERROR_INCOMPATIBLE_DRIVER)
        throw NoDeviceError("no Vulkan driver found (vkCreateInstance: VK_ERROR_INCOMPATIBLE_DRIVER); "
                            "install mesa-vulkan-drivers for the lavapipe CPU driver");
    VK_CHECK(r);

    if (options.validation) {
        auto create = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
            vkGetInstanceProcAddr(instance_, "vkCreateDebugUtilsMessengerEXT"));
        if (!create) throw NoDeviceError("vkCreateDebugUtilsMessengerEXT is not available");
        VkDebugUtilsMessengerCreateInfoEXT plain = messenger_info(counter_.get());
        VK_CHECK(create(instance_, &plain, nullptr, &messenger_));
    }
}

void Context::pick_device(const ContextOptions& options) {
    uint32_t n = 0;
    VK_CHECK(vkEnumeratePhysicalDevices(instance_, &n, nullptr));
    if (n == 0)
        throw NoDeviceError("no Vulkan device found; install mesa-vulkan-drivers for the lavapipe CPU driver");
    std::vector<VkPhysicalDevice> devices(n);
    VK_CHECK(vkEnumeratePhysicalDevices(instance_, &n, devices.data()));

    const std::string wanted = wanted_device(options);

    std::string rejected;
    int best_rank = 1 << 30;
    for (VkPhysicalDevice pd : devices) {
        VkPhysicalDeviceProperties props;
        vkGetPhysicalDeviceProperties(pd, &props);
        auto reject = [&](const std::string& why) { rejected += std::string("\n  ") + props.deviceName + ": " + why; };

        if (!wanted.empty() && std::string(props.deviceName).find(wanted) == std::string::npos) {
            reject("name does not contain '" + wanted + "'");
            continue;
        }
        if (props.apiVersion < VK_API_VERSION_1_3) {
            reject("Vulkan " + version_string(props.apiVersion) + " < 1.3");
            continue;
        }
        VkPhysicalDeviceVulkan13Features f13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
        VkPhysicalDeviceFeatures2 f2{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2};
        f2.pNext = &f13;
        vkGetPhysicalDeviceFeatures2(pd, &f2);
        if (!f13.dynamicRendering || !f13.synchronization2) {
            reject("no dynamicRendering or synchronization2");
            continue;
        }
        uint32_t ne = 0;
        vkEnumerateDeviceExtensionProperties(pd, nullptr, &ne, nullptr);
        std::vector<VkExtensionProperties> exts(ne);
        vkEnumerateDeviceExtensionProperties(pd, nullptr, &ne, exts.data());
        bool missing = false;
        for (const char* e : options.device_extensions)
            if (!has_extension(exts, e)) {
                reject(std::string("no ") + e);
                missing = true;
            }
        if (missing) continue;

        uint32_t nq = 0;
        vkGetPhysicalDeviceQueueFamilyProperties(pd, &nq, nullptr);
        std::vector<VkQueueFamilyProperties> queues(nq);
        vkGetPhysicalDeviceQueueFamilyProperties(pd, &nq, queues.data());
        uint32_t family = UINT32_MAX;
        for (uint32_t i = 0; i < nq; ++i)
            if (queues[i].queueFlags & VK_QUEUE_GRAPHICS_BIT) {
                family = i;
                break;
            }
        if (family == UINT32_MAX) {
            reject("no graphics queue");
            continue;
        }
        const int rank = type_rank(props.deviceType);
        if (rank < best_rank) {
            best_rank = rank;
            physical_ = pd;
            queue_family_ = family;
            properties_ = props;
        }
    }
    if (!physical_) throw NoDeviceError("no suitable Vulkan device:" + rejected);
    vkGetPhysicalDeviceMemoryProperties(physical_, &memory_);
}

void Context::create_device(const ContextOptions& options) {
    const float priority = 1.0f;
    VkDeviceQueueCreateInfo queue{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
    queue.queueFamilyIndex = queue_family_;
    queue.queueCount = 1;
    queue.pQueuePriorities = &priority;

    VkPhysicalDeviceVulkan13Features f13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
    f13.dynamicRendering = VK_TRUE;
    f13.synchronization2 = VK_TRUE;
    VkPhysicalDeviceFeatures2 f2{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2};
    f2.pNext = &f13;
    VkPhysicalDeviceFeatures offered{};
    vkGetPhysicalDeviceFeatures(physical_, &offered);
    sampler_anisotropy_ = offered.samplerAnisotropy == VK_TRUE;  // textures use it where the device has it
    f2.features.samplerAnisotropy = offered.samplerAnisotropy;

    VkDeviceCreateInfo info{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO};
    info.pNext = &f2;
    info.queueCreateInfoCount = 1;
    info.pQueueCreateInfos = &queue;
    info.enabledExtensionCount = static_cast<uint32_t>(options.device_extensions.size());
    info.ppEnabledExtensionNames = options.device_extensions.data();
    VK_CHECK(vkCreateDevice(physical_, &info, nullptr, &device_));
    vkGetDeviceQueue(device_, queue_family_, 0, &queue_);
}

}  // namespace lambert::vk
