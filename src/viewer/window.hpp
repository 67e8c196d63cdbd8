// Window: the only code that includes GLFW. One window with a Vulkan surface; input is
// collected per frame into plain data so nothing else sees the window system.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <vulkan/vulkan.h>

struct GLFWwindow;

namespace lambert {

enum class Key { Escape, Help, ToggleAmbient, ToggleDiffuse, ToggleSpecular, ToggleTextures, LightLeft, LightRight, LightUp, LightDown, ResetCamera,
                 Reload, Screenshot };

struct Input {
    std::vector<Key> keys;             // pressed since the last poll, in order
    double orbit_x = 0, orbit_y = 0;   // left-button drag, pixels
    double pan_x = 0, pan_y = 0;       // middle-button drag, pixels
    double zoom_y = 0;                 // right-button drag (pixels) plus wheel (x 40 pixels)
    bool close = false;                // the window's close button
};

class Window {
public:
    // Throws std::runtime_error when GLFW cannot start (no display) or has no Vulkan support.
    Window(uint32_t width, uint32_t height, const std::string& title);
    ~Window();
    Window(const Window&) = delete;
    Window& operator=(const Window&) = delete;

    // Instance extensions the surface needs.
    static std::vector<const char*> required_instance_extensions();
    // A surface for this window; the caller owns it.
    VkSurfaceKHR create_surface(VkInstance instance) const;

    Input poll();                           // non-blocking
    // Iconified, or a 0 x 0 framebuffer: nothing can be presented.
    bool minimized() const;
    // Blocks on events while minimized, at most `timeout_seconds`.
    void wait_while_minimized(double timeout_seconds);
    void framebuffer_size(uint32_t& w, uint32_t& h) const;
    bool take_resized();                    // a resize happened since the last call
    void set_title(const std::string& title);

    // For scripted robustness tests: ask the window system for a new size / to iconify / to restore.
    void request_size(uint32_t width, uint32_t height);
    void iconify();
    void restore();

private:
    static void on_key(GLFWwindow* w, int key, int scancode, int action, int mods);
    static void on_scroll(GLFWwindow* w, double dx, double dy);
    static void on_resize(GLFWwindow* w, int width, int height);

    GLFWwindow* window_ = nullptr;
    Input pending_;
    bool resized_ = false;
    double last_x_ = 0, last_y_ = 0;
};

}  // namespace lambert
