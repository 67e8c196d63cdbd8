#include "vk/driver_choice.hpp"

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <set>
#include <system_error>

#include <nlohmann/json.hpp>

namespace lambert::vk {
namespace {

constexpr const char* kLavapipeLibrary = "libvulkan_lvp.so";
constexpr const char* kLavapipeDeviceName = "llvmpipe";
constexpr std::uintmax_t kMaxManifestBytes = 64 * 1024;

std::string env_or(const char* name, const std::string& fallback) {
    const char* v = std::getenv(name);
    return (v && *v) ? std::string(v) : fallback;
}

std::vector<std::string> split_paths(const std::string& list) {
    std::vector<std::string> out;
    std::size_t start = 0;
    while (start <= list.size()) {
        const std::size_t end = std::min(list.find(':', start), list.size());
        if (end > start) out.push_back(list.substr(start, end - start));
        start = end + 1;
    }
    return out;
}

// EI_CLASS and e_machine of an ELF file; {0, 0} when it is not one.
std::pair<unsigned, unsigned> elf_kind(const std::filesystem::path& path) {
    std::ifstream f(path, std::ios::binary);
    unsigned char h[20] = {};
    if (!f.read(reinterpret_cast<char*>(h), sizeof h) || std::memcmp(h, "\x7f" "ELF", 4) != 0) return {0, 0};
    const unsigned machine = h[5] == 2 ? (unsigned(h[18]) << 8 | h[19]) : (unsigned(h[19]) << 8 | h[18]);
    return {h[4], machine};
}

bool loadable_here(const std::string& library_path) {
    if (library_path.find('/') == std::string::npos) return true;  // found by the dynamic linker's search
    std::error_code ec;
    if (!std::filesystem::is_regular_file(library_path, ec)) return false;
    static const std::pair<unsigned, unsigned> self = elf_kind("/proc/self/exe");
    return self.first == 0 || elf_kind(library_path) == self;
}

std::string lavapipe_library_of(const std::filesystem::path& manifest) {
    std::error_code ec;
    const std::uintmax_t size = std::filesystem::file_size(manifest, ec);
    if (ec || size > kMaxManifestBytes) return {};
    std::ifstream f(manifest);
    const std::string text{std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
    const nlohmann::json j = nlohmann::json::parse(text, nullptr, /*allow_exceptions=*/false);
    if (!j.is_object() || !j.contains("ICD") || !j["ICD"].is_object()) return {};
    const nlohmann::json& icd = j["ICD"];
    if (!icd.contains("library_path") || !icd["library_path"].is_string()) return {};
    const std::string library = icd["library_path"].get<std::string>();
    return std::filesystem::path(library).filename() == kLavapipeLibrary ? library : std::string();
}

}  // namespace

DriverChoice choose_drivers(const DriverEnvironment& env) {
    if (env.user_set) return {"", "the loader's own choice: VK_DRIVER_FILES, VK_ICD_FILENAMES or VK_ADD_DRIVER_FILES is set"};
    if (env.lavapipe_manifests.empty()) return {"", "every driver: lavapipe's manifest was not found"};
    std::string files;
    for (const std::string& m : env.lavapipe_manifests) files += (files.empty() ? "" : ":") + m;
    if (env.device_name.find(kLavapipeDeviceName) != std::string::npos)
        return {files, "lavapipe only: the device asked for is llvmpipe"};
    if (!env.device_name.empty()) return {"", "every driver: the device asked for may be any driver's"};
    if (env.gpu_device_nodes) return {"", "every driver: the machine has a GPU device node"};
    return {files, "lavapipe only: the machine has no GPU device node"};
}

std::vector<std::filesystem::path> driver_manifest_dirs() {
    const std::string home = env_or("HOME", "");
    std::vector<std::string> roots;
    const std::string config_home = env_or("XDG_CONFIG_HOME", home.empty() ? "" : home + "/.config");
    if (!config_home.empty()) roots.push_back(config_home);
    for (const std::string& d : split_paths(env_or("XDG_CONFIG_DIRS", "/etc/xdg"))) roots.push_back(d);
    roots.push_back("/etc");
    const std::string data_home = env_or("XDG_DATA_HOME", home.empty() ? "" : home + "/.local/share");
    if (!data_home.empty()) roots.push_back(data_home);
    for (const std::string& d : split_paths(env_or("XDG_DATA_DIRS", "/usr/local/share:/usr/share"))) roots.push_back(d);
    std::vector<std::filesystem::path> dirs;
    for (const std::string& r : roots) dirs.push_back(std::filesystem::path(r) / "vulkan" / "icd.d");
    return dirs;
}

std::vector<std::string> find_lavapipe_manifests(const std::vector<std::filesystem::path>& dirs) {
    std::vector<std::string> found;
    std::set<std::string> libraries;
    for (const std::filesystem::path& dir : dirs) {
        std::error_code ec;
        std::vector<std::filesystem::path> names;
        for (std::filesystem::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec))
            if (it->path().extension() == ".json") names.push_back(it->path());
        std::sort(names.begin(), names.end());
        for (const std::filesystem::path& m : names) {
            const std::string library = lavapipe_library_of(m);
            if (library.empty() || !loadable_here(library) || !libraries.insert(library).second) continue;
            found.push_back(m.string());
        }
    }
    return found;
}

bool has_gpu_device_nodes(const std::filesystem::path& dev) {
    std::error_code ec;
    if (std::filesystem::exists(dev / "dxg", ec)) return true;
    for (std::filesystem::directory_iterator it(dev / "dri", ec), end; !ec && it != end; it.increment(ec)) {
        const std::string name = it->path().filename().string();
        if (name.rfind("renderD", 0) == 0 || name.rfind("card", 0) == 0) return true;
    }
    ec.clear();
    for (std::filesystem::directory_iterator it(dev, ec), end; !ec && it != end; it.increment(ec))
        if (it->path().filename().string().rfind("nvidia", 0) == 0) return true;
    return false;
}

DriverEnvironment probe_driver_environment(const std::string& device_name) {
    DriverEnvironment env;
    for (const char* v : {"VK_DRIVER_FILES", "VK_ICD_FILENAMES", "VK_ADD_DRIVER_FILES"})
        if (std::getenv(v) != nullptr) env.user_set = true;
    env.device_name = device_name;
    if (env.user_set) return env;  // nothing else matters then
    env.gpu_device_nodes = has_gpu_device_nodes();
    env.lavapipe_manifests = find_lavapipe_manifests(driver_manifest_dirs());
    return env;
}

ScopedDriverFiles::ScopedDriverFiles(const std::string& files) {
    if (files.empty()) return;
    ::setenv("VK_DRIVER_FILES", files.c_str(), 1);
    ::setenv("VK_ICD_FILENAMES", files.c_str(), 1);
    set_ = true;
}

ScopedDriverFiles::~ScopedDriverFiles() {
    if (!set_) return;
    ::unsetenv("VK_DRIVER_FILES");
    ::unsetenv("VK_ICD_FILENAMES");
}

}  // namespace lambert::vk
