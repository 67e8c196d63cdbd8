// Which Vulkan drivers (ICDs) the loader opens for a run. Left to itself, the loader opens every
// driver manifest it finds (on Debian: lavapipe, RADV, ANV and the older Intel driver), loads each
// library with its dependencies and asks each for devices. When the run is known to use lavapipe,
// opening only lavapipe's manifest is the same device for less start-up: the device asked for
// contains "llvmpipe" (lavapipe's device name), or no device is asked for and the machine has no
// GPU device node (/dev/dri/renderD*, /dev/dri/card*, /dev/nvidia*, /dev/dxg), so no GPU driver
// could offer a device anyway. Never when the user set VK_DRIVER_FILES, VK_ICD_FILENAMES or
// VK_ADD_DRIVER_FILES: the loader then does what they say. vk::Context falls back to every
// driver when lavapipe alone offers no suitable device (docs/performance.md#start-up).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace lambert::vk {

// What the choice depends on; probe_driver_environment() reads it from the process and machine.
struct DriverEnvironment {
    bool user_set = false;           // VK_DRIVER_FILES, VK_ICD_FILENAMES or VK_ADD_DRIVER_FILES is set
    std::string device_name;         // the device asked for (ContextOptions, LAMBERT_DEVICE); empty: any
    bool gpu_device_nodes = false;   // a GPU device node exists
    std::vector<std::string> lavapipe_manifests;  // lavapipe's manifests in the loader's folders
};

struct DriverChoice {
    // The manifests the loader is to open, ':'-separated; empty: the loader's own search.
    std::string files;
    std::string reason;  // why, for --explain and the docs' tables
};

DriverChoice choose_drivers(const DriverEnvironment& env);

// The loader's manifest folders on Linux, in its search order: $XDG_CONFIG_HOME (~/.config),
// $XDG_CONFIG_DIRS (/etc/xdg), /etc, $XDG_DATA_HOME (~/.local/share), $XDG_DATA_DIRS
// (/usr/local/share:/usr/share), each + /vulkan/icd.d.
std::vector<std::filesystem::path> driver_manifest_dirs();
// The manifests in `dirs` (*.json, at most 64 KiB, parsed as JSON; others skipped) whose
// ICD.library_path names libvulkan_lvp.so, in folder order and then by name; an absolute
// library path must exist and be an ELF file of this process's class and machine.
std::vector<std::string> find_lavapipe_manifests(const std::vector<std::filesystem::path>& dirs);
// Any of /dev/dri/renderD*, /dev/dri/card*, /dev/nvidia*, /dev/dxg under `dev` ("/dev").
bool has_gpu_device_nodes(const std::filesystem::path& dev = "/dev");
// The environment of this process and machine for a device asked for as `device_name`.
DriverEnvironment probe_driver_environment(const std::string& device_name);

// Sets VK_DRIVER_FILES and VK_ICD_FILENAMES (older loaders read only the latter) to `files` for
// this process while it lives, then unsets them, so that the loader's choice does not leak
// into child processes. Nothing when `files` is empty. Not thread-safe (setenv): use it where
// no other thread reads the environment, before the instance exists.
class ScopedDriverFiles {
public:
    explicit ScopedDriverFiles(const std::string& files);
    ~ScopedDriverFiles();
    ScopedDriverFiles(const ScopedDriverFiles&) = delete;
    ScopedDriverFiles& operator=(const ScopedDriverFiles&) = delete;

private:
    bool set_ = false;
};

}  // namespace lambert::vk
