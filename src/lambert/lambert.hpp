// lambert as a library: headless rendering of lambert's scenes into 8-bit RGBA buffers.
//
// The whole public API of the installed package (find_package(lambert) -> lambert::core, see
// docs/install.md). Self-contained: it needs the C++ standard library only; Vulkan, the
// renderer and the loaders stay behind the pimpl.
//
//     lambert::Headless gpu;                    // a Vulkan device (lavapipe where there is no GPU)
//     gpu.load_scene("default", 640, 360);      // or a scene file (.json), a model (.gltf/.glb/.obj)
//     const lambert::Image frame = gpu.render();
//
// Contracts: a Headless is not thread-safe (use one per thread); a moved-from one may only be
// destroyed or assigned to; every failure is thrown as a lambert::Error whose kind() says what
// went wrong.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace lambert {

// What went wrong; in parentheses the exit code of `lambert render` for the same failure.
enum class ErrorKind {
    usage,      // a bad argument: a zero size or one above the device's limits, no scene loaded (2)
    input,      // a scene or model that cannot be used; the message names the file and why (3)
    no_device,  // no Vulkan driver, no suitable device, or the validation layer is missing (5)
    vulkan,     // a Vulkan call failed (6)
    internal,   // out of memory, or a bug of lambert's (1)
};

class Error : public std::runtime_error {
public:
    Error(ErrorKind kind, const std::string& message) : std::runtime_error(message), kind_(kind) {}
    ErrorKind kind() const noexcept { return kind_; }

private:
    ErrorKind kind_;
};

// One frame. Each channel is the lighting formula's value as round(255 * clamp(v, 0, 1)),
// without gamma, exactly the pixels of the PNG `lambert render` writes; alpha is 255.
struct Image {
    uint32_t width = 0;
    uint32_t height = 0;
    std::vector<uint8_t> rgba;  // width * height * 4 bytes, rows top to bottom, no padding

    // The 4 bytes R, G, B, A of pixel (x, y); (0, 0) is the top-left corner.
    const uint8_t* pixel(uint32_t x, uint32_t y) const { return rgba.data() + 4 * (std::size_t(y) * width + x); }
};

struct HeadlessOptions {
    // The first device whose name contains this text; empty: the first suitable device in the
    // order discrete, integrated, virtual, CPU (the LAMBERT_DEVICE variable overrides empty).
    std::string device;
    // The Khronos validation layer: its messages go to stderr and count in validation_messages().
    bool validation = false;
};

class Headless {
public:
    // Opens the Vulkan instance and device.
    explicit Headless(const HeadlessOptions& options = {});
    ~Headless();
    Headless(Headless&&) noexcept;
    Headless& operator=(Headless&&) noexcept;

    std::string device_name() const;

    // Loads `scene` as `lambert render SCENE` does: "default" or "clear" (built in), a scene
    // file (.json), or a model (.gltf, .glb, .obj) shown with a fitted camera, for images of
    // width x height, and uploads it to the device. Replaces the scene loaded before; after a
    // failure no scene is loaded. Relative paths are relative to the working folder.
    void load_scene(const std::string& scene, uint32_t width, uint32_t height);

    // One frame of the loaded scene from its camera.
    Image render();

    // `frames` frames of a turntable, as `lambert render --frames N --turn DEG`: frame k has the
    // camera turned by turn_degrees * k / frames about its up axis through its target (frame 0
    // equals render()). Calls on_frame(k, image) for k = 0, 1, ... in order; the image is valid
    // during the call only.
    void render_turntable(uint32_t frames, double turn_degrees,
                          const std::function<void(uint32_t frame, const Image& image)>& on_frame);

    // Validation messages so far (0 without HeadlessOptions::validation).
    uint32_t validation_messages() const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

// The library's version: project(VERSION) of the build, e.g. "0.1.0".
std::string version();

}  // namespace lambert
