#include "viewer/window.hpp"

#include <algorithm>
#include <cstdlib>
#include <stdexcept>
#include <utility>

#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>

#include "vk/check.hpp"

namespace lambert {
namespace {

Window* self(GLFWwindow* w) { return static_cast<Window*>(glfwGetWindowUserPointer(w)); }

void start_glfw() {
    static bool started = false;
    if (started) return;
    if (!glfwInit()) {
        const char* why = nullptr;
        glfwGetError(&why);
        // No display is a set-up problem of the machine, like no device (exit 5), not a bug.
        throw vk::NoDeviceError(std::string("cannot open a window: ") + (why ? why : "glfwInit failed") +
                                 " (is DISPLAY set? use `lambert render` for headless output)");
    }
    if (!glfwVulkanSupported()) throw vk::NoDeviceError("GLFW found no Vulkan loader for windows");
    started = true;
    std::atexit(glfwTerminate);
}

}  // namespace

Window::Window(uint32_t width, uint32_t height, const std::string& title) {
    start_glfw();
    glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
    glfwWindowHint(GLFW_RESIZABLE, GLFW_TRUE);
    window_ = glfwCreateWindow(int(width), int(height), title.c_str(), nullptr, nullptr);
    if (!window_) throw vk::NoDeviceError("cannot create a " + std::to_string(width) + "x" + std::to_string(height) + " window");
    glfwSetWindowUserPointer(window_, this);
    glfwSetKeyCallback(window_, on_key);
    glfwSetScrollCallback(window_, on_scroll);
    glfwSetFramebufferSizeCallback(window_, on_resize);
    glfwGetCursorPos(window_, &last_x_, &last_y_);
}

Window::~Window() {
    if (window_) glfwDestroyWindow(window_);
}

std::vector<const char*> Window::required_instance_extensions() {
    start_glfw();
    uint32_t n = 0;
    const char** names = glfwGetRequiredInstanceExtensions(&n);
    if (!names) throw vk::NoDeviceError("the window system offers no Vulkan surface extension");
    return std::vector<const char*>(names, names + n);
}

VkSurfaceKHR Window::create_surface(VkInstance instance) const {
    VkSurfaceKHR surface = VK_NULL_HANDLE;
    VK_CHECK(glfwCreateWindowSurface(instance, window_, nullptr, &surface));
    return surface;
}

void Window::on_key(GLFWwindow* w, int key, int, int action, int) {
    if (action != GLFW_PRESS && action != GLFW_REPEAT) return;
    Input& in = self(w)->pending_;
    switch (key) {
        case GLFW_KEY_ESCAPE: in.keys.push_back(Key::Escape); break;
        case GLFW_KEY_H: in.keys.push_back(Key::Help); break;
        case GLFW_KEY_A: in.keys.push_back(Key::ToggleAmbient); break;
        case GLFW_KEY_D: in.keys.push_back(Key::ToggleDiffuse); break;
        case GLFW_KEY_P: in.keys.push_back(Key::ToggleSpecular); break;
        case GLFW_KEY_T: in.keys.push_back(Key::ToggleTextures); break;
        case GLFW_KEY_LEFT: in.keys.push_back(Key::LightLeft); break;
        case GLFW_KEY_RIGHT: in.keys.push_back(Key::LightRight); break;
        case GLFW_KEY_UP: in.keys.push_back(Key::LightUp); break;
        case GLFW_KEY_DOWN: in.keys.push_back(Key::LightDown); break;
        case GLFW_KEY_C: in.keys.push_back(Key::ResetCamera); break;
        case GLFW_KEY_R: in.keys.push_back(Key::Reload); break;
        case GLFW_KEY_S: in.keys.push_back(Key::Screenshot); break;
        default: break;
    }
}

void Window::on_scroll(GLFWwindow* w, double, double dy) { self(w)->pending_.zoom_y -= 40.0 * dy; }

void Window::on_resize(GLFWwindow* w, int, int) { self(w)->resized_ = true; }

Input Window::poll() {
    glfwPollEvents();
    double x = 0, y = 0;
    glfwGetCursorPos(window_, &x, &y);
    const double dx = x - last_x_, dy = y - last_y_;
    last_x_ = x;
    last_y_ = y;
    if (glfwGetMouseButton(window_, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS) {
        pending_.orbit_x += dx;
        pending_.orbit_y += dy;
    }
    if (glfwGetMouseButton(window_, GLFW_MOUSE_BUTTON_MIDDLE) == GLFW_PRESS) {
        pending_.pan_x += dx;
        pending_.pan_y += dy;
    }
    if (glfwGetMouseButton(window_, GLFW_MOUSE_BUTTON_RIGHT) == GLFW_PRESS) pending_.zoom_y += dy;
    pending_.close = glfwWindowShouldClose(window_) != 0;
    Input out = std::move(pending_);
    pending_ = Input{};
    return out;
}

bool Window::minimized() const {
    int w = 0, h = 0;
    glfwGetFramebufferSize(window_, &w, &h);
    return w == 0 || h == 0 || glfwGetWindowAttrib(window_, GLFW_ICONIFIED) != 0;
}

void Window::wait_while_minimized(double timeout_seconds) {
    const double until = glfwGetTime() + timeout_seconds;
    while (minimized() && !glfwWindowShouldClose(window_) && glfwGetTime() < until) glfwWaitEventsTimeout(0.05);
}

void Window::framebuffer_size(uint32_t& w, uint32_t& h) const {
    int iw = 0, ih = 0;
    glfwGetFramebufferSize(window_, &iw, &ih);
    w = uint32_t(std::max(iw, 0));
    h = uint32_t(std::max(ih, 0));
}

bool Window::take_resized() { return std::exchange(resized_, false); }

void Window::set_title(const std::string& title) { glfwSetWindowTitle(window_, title.c_str()); }

void Window::request_size(uint32_t width, uint32_t height) { glfwSetWindowSize(window_, int(width), int(height)); }
void Window::iconify() { glfwIconifyWindow(window_); }
void Window::restore() { glfwRestoreWindow(window_); }

}  // namespace lambert
