#include "viewer/viewer.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "image/png_io.hpp"
#include "render/frame_images.hpp"
#include "render/frame_loop.hpp"
#include "render/renderer.hpp"
#include "scene/input_error.hpp"
#include "scene/mesh_lod.hpp"
#include "scene/scene_source.hpp"
#include "viewer/orbit_camera.hpp"
#include "viewer/shader_reload.hpp"
#include "viewer/swapchain_presenter.hpp"
#include "viewer/window.hpp"
#include "vk/check.hpp"
#include "vk/context.hpp"

namespace lambert {

const char* viewer_keys_help() {
    return "lambert view keys:\n"
           "  left drag: orbit   middle drag: pan   right drag / wheel: zoom\n"
           "  a: toggle ambient  d: toggle diffuse  p: toggle specular  t: toggle textures\n"
           "  arrows: turn the lights (directions, and point and spot lights about the scene's centre)\n"
           "  c: reset camera    r: reload scene and shaders   s: screenshot   h: this help   Esc: quit\n";
}

namespace {

constexpr uint32_t kFramesInFlight = 2;

// `samples` as flag bits once the device is known to render them (UnsupportedSamples if not).
VkSampleCountFlagBits checked_samples(const vk::Context& ctx, uint32_t samples) {
    try {
        check_samples(ctx, static_cast<VkSampleCountFlagBits>(samples));
    } catch (const std::invalid_argument& e) {
        throw UnsupportedSamples(e.what());
    }
    return static_cast<VkSampleCountFlagBits>(samples);
}


// What the keys change on top of the scene's own lighting.
struct LightControls {
    bool ambient = true, diffuse = true, specular = true;
    double yaw = 0.0, pitch = 0.0;  // rotation of every light, radians

    // Turns directions, and point and spot lights about `centre`; switches terms off. Ambient
    // off clears the scene's and every light's ambient.
    Lighting apply(const Lighting& base, const glm::dvec3& centre) const {
        Lighting l = base;
        if (!ambient) l.ambient = glm::dvec3(0.0);
        const glm::dmat3 r(glm::rotate(glm::rotate(glm::dmat4(1.0), yaw, {0.0, 1.0, 0.0}), pitch, {1.0, 0.0, 0.0}));
        for (Light& d : l.lights) {
            d.direction = r * d.direction;
            d.position = centre + r * (d.position - centre);
            d.spot_direction = r * d.spot_direction;
            if (!ambient) d.ambient = glm::dvec3(0.0);
            if (!diffuse) d.diffuse = glm::dvec3(0.0);
            if (!specular) d.specular = glm::dvec3(0.0);
        }
        return l;
    }
};

class Viewer {
public:
    explicit Viewer(const ViewerOptions& o);
    ~Viewer();
    ViewerResult run();

private:
    void recreate_swapchain();
    bool draw_frame(bool screenshot);
    void handle(const Input& in, bool& quit, bool& screenshot);
    void reload();
    void save_screenshot(const FrameImages& images, const std::filesystem::path& path);
    void simplify(Scene& scene, Extent extent) const;
    vk::ContextOptions context_options() const;

    ViewerOptions options_;
    Window window_;
    vk::Context ctx_;
    SwapchainPresenter presenter_;  // the frame loop's target: the swapchain and each slot's images
    Renderer renderer_;
    Scene scene_;
    OrbitCamera orbit_;
    LightControls lights_;
    FrameLoop loop_;                // after presenter_: destroyed first, once its frames are done
    bool needs_recreate_ = true;
    uint32_t screenshot_count_ = 0;
    uint32_t minimized_waits_ = 0;  // loop turns that found the window minimized
    uint32_t recreations_ = 0;      // swapchain (re)creations
    std::vector<double> frame_ms_;
};

// --lod-error: the scene simplified for its camera at load (scene/mesh_lod.hpp); nothing without it.
void Viewer::simplify(Scene& scene, Extent extent) const {
    if (options_.lod_error == 0.0) return;
    uint64_t before = 0, after = 0;
    for (const LodMesh& m : simplify_for_lod(scene, options_.lod_error, LodView{scene.camera, extent, false})) {
        before += m.triangles_before;
        after += m.triangles_after;
    }
    std::printf("lambert: level of detail (--lod-error %g px from the first view): %llu of %llu triangles kept\n",
                options_.lod_error, static_cast<unsigned long long>(after), static_cast<unsigned long long>(before));
}

vk::ContextOptions Viewer::context_options() const {
    vk::ContextOptions o;
    o.validation = options_.validation;
    o.device_name = options_.device;
    o.instance_extensions = Window::required_instance_extensions();
    o.device_extensions = {VK_KHR_SWAPCHAIN_EXTENSION_NAME};
    return o;
}

Viewer::Viewer(const ViewerOptions& o)
    : options_(o),
      window_(o.size.width, o.size.height, "lambert"),
      ctx_(context_options()),
      presenter_(ctx_, window_.create_surface(ctx_.instance()), kFramesInFlight, checked_samples(ctx_, o.msaa)),
      renderer_(ctx_, {FrameImages::kFormat.color, FrameImages::kFormat.depth, static_cast<VkSampleCountFlagBits>(o.msaa)},
                kFramesInFlight),
      loop_(ctx_, presenter_) {
    SceneFileOptions so;
    so.aspect = o.size.aspect();
    so.limits = o.limits;
    so.camera = o.camera;
    so.import = o.import;
    scene_ = load_scene(o.scene, so);
    for (const std::string& w : scene_.warnings) std::fprintf(stderr, "lambert: warning: %s\n", w.c_str());
    simplify(scene_, o.size);
    renderer_.set_scene(scene_, o.variant);
    orbit_ = OrbitCamera(scene_.camera);
}

Viewer::~Viewer() {
    // One wait at shutdown: everything the loop, presenter and renderer own is idle after it.
    vkDeviceWaitIdle(ctx_.device());
}

void Viewer::recreate_swapchain() {
    uint32_t w = 0, h = 0;
    window_.framebuffer_size(w, h);
    if (w == 0 || h == 0) return;  // minimized: keep needs_recreate_ set
    loop_.finish_all();
    presenter_.recreate(w, h);  // waits for the device to be idle first
    ++recreations_;
    needs_recreate_ = false;
}

void Viewer::save_screenshot(const FrameImages& images, const std::filesystem::path& path) {
    write_png(path, images.pixels());
    std::printf("lambert: saved %s (%ux%u)\n", path.c_str(), images.extent().width, images.extent().height);
}

// Records, submits and presents one frame through the frame loop. Returns false when nothing
// was drawn (swapchain out of date); a screenshot waits for its frame and saves it.
bool Viewer::draw_frame(bool screenshot) {
    renderer_.set_lighting(lights_.apply(scene_.lighting, scene_.camera.target));
    presenter_.set_readback(screenshot);
    const bool drawn = loop_.submit(renderer_, orbit_.camera());
    if (presenter_.out_of_date()) needs_recreate_ = true;
    if (!drawn) return false;
    if (screenshot) {
        const uint32_t slot = loop_.wait(loop_.submitted() - 1);
        std::filesystem::path path = options_.screenshot;
        if (path.empty()) path = "lambert-view-" + std::to_string(++screenshot_count_) + ".png";
        save_screenshot(presenter_.images(slot), path);
    }
    return true;
}

void Viewer::reload() {
    VK_CHECK(vkDeviceWaitIdle(ctx_.device()));
    if (options_.scene != "default" && options_.scene != "clear") {
        try {
            SceneFileOptions so;
            so.aspect = presenter_.extent().width / double(std::max(1u, presenter_.extent().height));
            so.limits = options_.limits;
            so.camera = options_.camera;
            so.import = options_.import;
            Scene fresh = load_scene(options_.scene, so);
            for (const std::string& w : fresh.warnings) std::fprintf(stderr, "lambert: warning: %s\n", w.c_str());
            simplify(fresh, {presenter_.extent().width, std::max(1u, presenter_.extent().height)});
            renderer_.set_scene(fresh, options_.variant);
            scene_ = std::move(fresh);
            std::printf("lambert: reloaded %s\n", options_.scene.c_str());
        } catch (const std::exception& e) {
            std::fprintf(stderr, "lambert: reload kept the last good scene: %s\n", e.what());
        }
    }
    if (!options_.shader_dir.empty()) reload_shaders(renderer_, options_.shader_dir);
}

void Viewer::handle(const Input& in, bool& quit, bool& screenshot) {
    const Extent e{presenter_.extent().width, presenter_.extent().height};
    const double scale = 1.0 / std::max(1u, e.height);
    if (in.orbit_x != 0 || in.orbit_y != 0) orbit_.orbit(in.orbit_x * scale * 3.0, in.orbit_y * scale * 3.0);
    if (in.pan_x != 0 || in.pan_y != 0) orbit_.pan(in.pan_x * scale, in.pan_y * scale);
    if (in.zoom_y != 0) orbit_.zoom(std::exp(in.zoom_y * scale * 2.0));
    const double step = 5.0 * std::numbers::pi / 180.0;
    for (Key k : in.keys) switch (k) {
            case Key::Escape: quit = true; break;
            case Key::Help: std::fputs(viewer_keys_help(), stdout); break;
            case Key::ToggleAmbient: lights_.ambient = !lights_.ambient; break;
            case Key::ToggleDiffuse: lights_.diffuse = !lights_.diffuse; break;
            case Key::ToggleSpecular: lights_.specular = !lights_.specular; break;
            case Key::ToggleTextures: renderer_.set_textures_shown(!renderer_.textures_shown()); break;
            case Key::LightLeft: lights_.yaw -= step; break;
            case Key::LightRight: lights_.yaw += step; break;
            case Key::LightUp: lights_.pitch -= step; break;
            case Key::LightDown: lights_.pitch += step; break;
            case Key::ResetCamera: orbit_.reset(); break;
            case Key::Reload: reload(); break;
            case Key::Screenshot: screenshot = true; break;
        }
    if (in.close) quit = true;
}

ViewerResult Viewer::run() {
    using clock = std::chrono::steady_clock;
    std::fputs(viewer_keys_help(), stdout);
    std::fflush(stdout);  // scripts wait for this line: the scene is loaded
    auto last = clock::now(), last_title = last;
    uint32_t presented = 0, cycle_step = 0;
    bool reloaded = false;
    const bool scripted = options_.frames > 0;
    for (;;) {
        bool quit = false, screenshot = false;
        handle(window_.poll(), quit, screenshot);
        if (quit) break;
        if (options_.reload_after != 0 && presented == options_.reload_after && !reloaded) {
            reload();
            reloaded = true;
        }
        if (window_.take_resized()) needs_recreate_ = true;
        if (window_.minimized()) {  // render nothing until the window comes back
            ++minimized_waits_;
            if (scripted) window_.restore();
            window_.wait_while_minimized(scripted ? 1.0 : 1e9);
            needs_recreate_ = true;
            continue;
        }
        if (needs_recreate_) {
            recreate_swapchain();
            if (needs_recreate_) continue;  // the surface reported 0 x 0
        }
        // Robustness script: resize, minimize and restore while frames are in flight.
        if (options_.resize_cycles > 0 && cycle_step < 3 * options_.resize_cycles && presented % 2 == 1) {
            switch (cycle_step % 3) {
                case 0:
                    window_.request_size(160 + (cycle_step * 37) % 480, 120 + (cycle_step * 53) % 360);
                    needs_recreate_ = true;
                    break;
                case 1: window_.iconify(); break;
                case 2: window_.restore(); break;
            }
            ++cycle_step;
        }
        const bool last_scripted = scripted && presented + 1 >= options_.frames &&
                                   cycle_step >= 3 * options_.resize_cycles;
        if (!draw_frame(screenshot || (last_scripted && !options_.screenshot.empty()))) continue;
        ++presented;

        const auto now = clock::now();
        frame_ms_.push_back(std::chrono::duration<double, std::milli>(now - last).count());
        last = now;
        if (now - last_title > std::chrono::milliseconds(500)) {
            char title[256];
            std::snprintf(title, sizeof title, "lambert - %s - %.1f ms", scene_.name.c_str(), frame_ms_.back());
            window_.set_title(title);
            last_title = now;
        }
        if (last_scripted) break;
    }
    VK_CHECK(vkDeviceWaitIdle(ctx_.device()));
    if (options_.print_frame_times && frame_ms_.size() > 1) {
        std::vector<double> t(frame_ms_.begin() + 1, frame_ms_.end());  // the first includes start-up
        std::sort(t.begin(), t.end());
        std::printf("frames: %zu, median frame time %.2f ms at %ux%u, %u minimized waits, %u swapchain recreations\n",
                    t.size(), t[t.size() / 2], presenter_.extent().width, presenter_.extent().height, minimized_waits_,
                    recreations_);
    }
    return {ctx_.message_count()};
}

}  // namespace

ViewerResult run_viewer(const ViewerOptions& options) {
    Viewer viewer(options);
    return viewer.run();
}

}  // namespace lambert
