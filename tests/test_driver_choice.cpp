// Which Vulkan drivers the loader is told to open (vk/driver_choice.hpp): the decision from its
// inputs, the manifest search on a made-up folder tree, and a Context on this machine (with the
// validation layer on) that opens lavapipe's manifest alone, leaves the environment as it found
// it and falls back to every driver when lavapipe cannot be used.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

#include <gtest/gtest.h>

#include "vk/check.hpp"
#include "vk/context.hpp"
#include "vk/driver_choice.hpp"

namespace lambert::vk {
namespace {

namespace fs = std::filesystem;

DriverEnvironment machine_without_gpu() {
    DriverEnvironment env;
    env.lavapipe_manifests = {"/usr/share/vulkan/icd.d/lvp_icd.x86_64.json"};
    return env;
}

TEST(DriverChoice, NoGpuNodeAndNoDeviceNamedOpensLavapipeOnly) {
    const DriverChoice c = choose_drivers(machine_without_gpu());
    EXPECT_EQ(c.files, "/usr/share/vulkan/icd.d/lvp_icd.x86_64.json");
    EXPECT_NE(c.reason.find("no GPU device node"), std::string::npos) << c.reason;
}

TEST(DriverChoice, LlvmpipeNamedOpensLavapipeOnlyEvenWithAGpu) {
    DriverEnvironment env = machine_without_gpu();
    env.gpu_device_nodes = true;
    env.device_name = "llvmpipe";
    EXPECT_EQ(choose_drivers(env).files, env.lavapipe_manifests.front());
}

TEST(DriverChoice, AGpuNodeKeepsEveryDriver) {
    DriverEnvironment env = machine_without_gpu();
    env.gpu_device_nodes = true;
    EXPECT_EQ(choose_drivers(env).files, "");
}

TEST(DriverChoice, AnotherDeviceNamedKeepsEveryDriver) {
    DriverEnvironment env = machine_without_gpu();
    env.device_name = "SwiftShader";
    EXPECT_EQ(choose_drivers(env).files, "");
}

TEST(DriverChoice, TheUsersVariablesWin) {
    DriverEnvironment env = machine_without_gpu();
    env.user_set = true;
    env.device_name = "llvmpipe";
    EXPECT_EQ(choose_drivers(env).files, "");
}

TEST(DriverChoice, NoLavapipeManifestKeepsEveryDriver) {
    DriverEnvironment env;
    EXPECT_EQ(choose_drivers(env).files, "");
}

TEST(DriverChoice, SeveralManifestsAreAllPassed) {
    DriverEnvironment env = machine_without_gpu();
    env.lavapipe_manifests.push_back("/opt/mesa/share/vulkan/icd.d/lvp_icd.x86_64.json");
    EXPECT_EQ(choose_drivers(env).files,
              "/usr/share/vulkan/icd.d/lvp_icd.x86_64.json:/opt/mesa/share/vulkan/icd.d/lvp_icd.x86_64.json");
}

class ManifestTree : public ::testing::Test {
protected:
    void SetUp() override {
        root_ = fs::temp_directory_path() / ("lambert-icd-" + std::to_string(::getpid()));
        fs::remove_all(root_);
        fs::create_directories(root_ / "a");
        fs::create_directories(root_ / "b");
        fs::create_directories(root_ / "dev/dri");
    }
    void TearDown() override { fs::remove_all(root_); }
    void write(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }
    static std::string manifest(const std::string& library) {
        return R"({"file_format_version": "1.0.0", "ICD": {"library_path": ")" + library + R"(", "api_version": "1.3.230"}})";
    }
    fs::path root_;
};

TEST_F(ManifestTree, FindsLavapipeByItsLibraryInSearchOrder) {
    const std::string self = fs::canonical("/proc/self/exe").string();  // an ELF file of this machine's kind
    const fs::path lib = root_ / "libvulkan_lvp.so";
    fs::copy_file(self, lib);
    write(root_ / "a/radeon_icd.x86_64.json", manifest("/usr/lib/libvulkan_radeon.so"));
    write(root_ / "a/lvp_icd.json", manifest(lib.string()));
    write(root_ / "b/lvp_icd.other.json", manifest("libvulkan_lvp.so"));          // bare name: the linker's search
    write(root_ / "b/lvp_missing.json", manifest((root_ / "gone/libvulkan_lvp.so").string()));
    write(root_ / "b/broken.json", "{ not json");
    write(root_ / "b/notes.txt", manifest(lib.string()));
    const std::vector<std::string> found = find_lavapipe_manifests({root_ / "a", root_ / "b", root_ / "missing"});
    ASSERT_EQ(found.size(), 2u);
    EXPECT_EQ(found[0], (root_ / "a/lvp_icd.json").string());
    EXPECT_EQ(found[1], (root_ / "b/lvp_icd.other.json").string());
}

TEST_F(ManifestTree, SkipsALibraryOfAnotherKindAndDuplicates) {
    const fs::path text_file = root_ / "libvulkan_lvp.so";
    write(text_file, "not an ELF file");
    write(root_ / "a/lvp_icd.json", manifest(text_file.string()));
    write(root_ / "a/x.json", manifest("libvulkan_lvp.so"));
    write(root_ / "b/y.json", manifest("libvulkan_lvp.so"));  // the same library again
    const std::vector<std::string> found = find_lavapipe_manifests({root_ / "a", root_ / "b"});
    ASSERT_EQ(found.size(), 1u);
    EXPECT_EQ(found[0], (root_ / "a/x.json").string());
}

TEST_F(ManifestTree, GpuDeviceNodes) {
    EXPECT_FALSE(has_gpu_device_nodes(root_ / "dev"));
    write(root_ / "dev/dri/renderD128", "");
    EXPECT_TRUE(has_gpu_device_nodes(root_ / "dev"));
    fs::remove(root_ / "dev/dri/renderD128");
    write(root_ / "dev/nvidia0", "");
    EXPECT_TRUE(has_gpu_device_nodes(root_ / "dev"));
    fs::remove(root_ / "dev/nvidia0");
    write(root_ / "dev/dxg", "");
    EXPECT_TRUE(has_gpu_device_nodes(root_ / "dev"));
}

TEST(DriverFiles, ScopedVariablesAreUnsetAfterwards) {
    ASSERT_EQ(std::getenv("VK_DRIVER_FILES"), nullptr);
    {
        const ScopedDriverFiles scope("/x.json");
        ASSERT_NE(std::getenv("VK_DRIVER_FILES"), nullptr);
        EXPECT_STREQ(std::getenv("VK_DRIVER_FILES"), "/x.json");
        EXPECT_STREQ(std::getenv("VK_ICD_FILENAMES"), "/x.json");
    }
    EXPECT_EQ(std::getenv("VK_DRIVER_FILES"), nullptr);
    EXPECT_EQ(std::getenv("VK_ICD_FILENAMES"), nullptr);
}

// On this machine (lavapipe, and in CI no GPU): the Context opens lavapipe's manifest alone and
// gets the same device as the loader's own search, and nothing is left in the environment.
TEST(DriverChoiceGpu, ContextOpensOnlyLavapipeAndGetsTheSameDevice) {
    const DriverEnvironment env = probe_driver_environment("llvmpipe");
    if (env.user_set || env.lavapipe_manifests.empty()) GTEST_SKIP() << "driver variables set, or no lavapipe manifest";
    ContextOptions options;
    options.validation = true;
    options.device_name = "llvmpipe";
    std::string chosen_name;
    {
        const Context ctx(options);
        EXPECT_EQ(ctx.driver_files(), choose_drivers(env).files);
        EXPECT_NE(ctx.driver_reason().find("lavapipe only"), std::string::npos) << ctx.driver_reason();
        chosen_name = ctx.properties().deviceName;
        EXPECT_EQ(ctx.message_count(), 0u);
    }
    EXPECT_EQ(std::getenv("VK_DRIVER_FILES"), nullptr);
    EXPECT_EQ(std::getenv("VK_ICD_FILENAMES"), nullptr);
    options.only_needed_drivers = false;
    const Context every(options);
    EXPECT_EQ(every.driver_files(), "");
    EXPECT_EQ(chosen_name, every.properties().deviceName);
    EXPECT_EQ(every.message_count(), 0u);
}

// Manifests that cannot be used (a file that is not there): the Context falls back to every
// driver, finds the same device, and the failed attempt leaves no message behind.
TEST(DriverChoiceGpu, FallsBackToEveryDriverWhenTheChosenOnesFail) {
    ContextOptions options;
    options.validation = true;
    options.drivers = DriverChoice{"/nonexistent/lambert/lvp_icd.json", "lavapipe only: test"};
    const Context ctx(options);
    EXPECT_EQ(ctx.driver_files(), "");
    EXPECT_NE(ctx.driver_reason().find("no suitable device"), std::string::npos) << ctx.driver_reason();
    EXPECT_EQ(ctx.message_count(), 0u);
    EXPECT_EQ(std::getenv("VK_DRIVER_FILES"), nullptr);
}

}  // namespace
}  // namespace lambert::vk
