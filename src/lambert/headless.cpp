// lambert::Headless: the library facade over vk::Context, load_scene, Renderer and
// OffscreenTarget, translating their exceptions into lambert::Error.
#include "lambert/lambert.hpp"

#include <algorithm>
#include <new>
#include <numbers>
#include <optional>
#include <utility>

#include "image/image.hpp"
#include "math/camera.hpp"
#include "render/frame_images.hpp"
#include "render/offscreen_target.hpp"
#include "render/renderer.hpp"
#include "scene/input_error.hpp"
#include "scene/scene_source.hpp"
#include "vk/check.hpp"
#include "vk/context.hpp"

#ifndef LAMBERT_VERSION
#error "LAMBERT_VERSION must be the project version (CMakeLists.txt sets it)"
#endif

namespace lambert {
namespace {

// Runs f, rethrowing what lambert's internals throw as lambert::Error.
template <class F>
auto translated(F&& f) -> decltype(f()) {
    try {
        return f();
    } catch (const Error&) {
        throw;
    } catch (const InputError& e) {
        throw Error(ErrorKind::input, e.what());
    } catch (const vk::NoDeviceError& e) {
        throw Error(ErrorKind::no_device, e.what());
    } catch (const vk::VulkanError& e) {
        throw Error(ErrorKind::vulkan, std::string("Vulkan error: ") + e.what());
    } catch (const std::invalid_argument& e) {  // sizes: check_extent, OffscreenTarget
        throw Error(ErrorKind::usage, e.what());
    } catch (const std::bad_alloc&) {
        throw Error(ErrorKind::internal, "out of memory");
    } catch (const std::exception& e) {
        throw Error(ErrorKind::internal, std::string("internal error: ") + e.what());
    }
}

vk::ContextOptions context_options(const HeadlessOptions& o) {
    vk::ContextOptions co;
    co.validation = o.validation;
    co.device_name = o.device;
    return co;
}

Image copy_of(const ImageView8& v) {
    Image image{v.width, v.height, std::vector<uint8_t>(std::size_t(v.width) * v.height * 4)};
    for (uint32_t y = 0; y < v.height; ++y)
        std::copy_n(v.data + y * v.row_pitch, 4 * std::size_t(v.width), image.rgba.data() + 4 * std::size_t(y) * v.width);
    return image;
}

}  // namespace

struct Headless::Impl {
    explicit Impl(const HeadlessOptions& o) : ctx(context_options(o)) {}

    // The loaded scene: its renderer (meshes, pipeline), target and camera. Empty: none.
    struct Loaded {
        std::unique_ptr<Renderer> renderer;
        std::unique_ptr<HeadlessFrames> target;
        Camera camera;
    };

    Loaded& loaded() {
        if (!scene.renderer) throw Error(ErrorKind::usage, "no scene loaded: call load_scene first");
        return scene;
    }

    vk::Context ctx;
    Loaded scene;
};

Headless::Headless(const HeadlessOptions& options)
    : impl_(translated([&] { return std::make_unique<Impl>(options); })) {}
Headless::~Headless() = default;
Headless::Headless(Headless&&) noexcept = default;
Headless& Headless::operator=(Headless&&) noexcept = default;

std::string Headless::device_name() const { return impl_->ctx.properties().deviceName; }

void Headless::load_scene(const std::string& scene, uint32_t width, uint32_t height) {
    impl_->scene = {};
    translated([&] {
        const Extent extent{width, height};
        check_extent(impl_->ctx, extent);  // a bad size before the scene is read
        SceneFileOptions options;
        options.aspect = extent.aspect();
        const Scene s = lambert::load_scene(scene, options);
        Impl::Loaded next;
        next.renderer = std::make_unique<Renderer>(impl_->ctx, OffscreenTarget::kFormat);
        next.renderer->set_scene(s);
        next.target = std::make_unique<HeadlessFrames>(impl_->ctx, extent);
        next.camera = s.camera;
        impl_->scene = std::move(next);
    });
}

Image Headless::render() {
    Impl::Loaded& s = impl_->loaded();
    return translated([&] { return copy_of(s.target->render(*s.renderer, s.camera)); });
}

void Headless::render_turntable(uint32_t frames, double turn_degrees,
                                const std::function<void(uint32_t, const Image&)>& on_frame) {
    Impl::Loaded& s = impl_->loaded();
    for (uint32_t k = 0; k < frames; ++k) {
        const Image image = translated([&] {
            const Camera camera = turntable(s.camera, turn_degrees * std::numbers::pi / 180.0 * k / frames);
            return copy_of(s.target->render(*s.renderer, camera));
        });
        on_frame(k, image);  // outside translated(): the caller's exceptions pass through as they are
    }
}

uint32_t Headless::validation_messages() const { return impl_->ctx.message_counter()->total(); }

std::string version() { return LAMBERT_VERSION; }

}  // namespace lambert
