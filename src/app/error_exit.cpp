#include "app/error_exit.hpp"

#include <cstdio>
#include <exception>
#include <new>

#include "app/exit_codes.hpp"
#include "app/interrupt.hpp"
#include "image/image_read.hpp"
#include "image/png_io.hpp"
#include "scene/camera_request.hpp"
#include "scene/input_error.hpp"
#include "vk/check.hpp"

namespace lambert {
namespace {

int report(int code, const std::string& text, std::string* message) {
    std::fprintf(stderr, "lambert: %s\n", text.c_str());
    if (message) *message = text;
    return code;
}

}  // namespace

int run_reporting_errors(const std::function<int()>& action, std::string* message) {
    try {
        return action();
    } catch (const Interrupted& e) {
        return report(interrupt_exit_code(e.signal()), std::string(e.what()) + ": stopped at a safe point, no partial file left",
                      message);
    } catch (const CameraRequestError& e) {  // camera options this scene cannot meet
        return report(kExitUsage, e.what(), message);
    } catch (const InputError& e) {
        return report(kExitInput, e.what(), message);
    } catch (const ImageReadError& e) {  // a reference image or a `diff` input
        return report(kExitInput, e.what(), message);
    } catch (const vk::NoDeviceError& e) {
        return report(kExitNoDevice, e.what(), message);
    } catch (const vk::VulkanError& e) {
        return report(kExitVulkan, std::string("Vulkan error: ") + e.what(), message);
    } catch (const ImageFileError& e) {
        return report(kExitOutput, e.what(), message);
    } catch (const std::bad_alloc&) {
        return report(kExitInternal, "out of memory", message);
    } catch (const std::exception& e) {
        return report(kExitInternal, std::string("internal error: ") + e.what(), message);
    }
}

}  // namespace lambert
