// The camera options of `render` (one frame and --frames alike) and `view`: --camera-position,
// --camera-target, --camera-up, --fov, --view, --azimuth, --elevation, --camera-index. Their
// text is checked while parsing (exit 2 with the option's name); what they mean is
// scene/camera_request.hpp (docs/cli.md#camera).
#pragma once

#include <cstdint>
#include <string>

#include "scene/camera_request.hpp"

namespace CLI { class App; class Option; }

namespace lambert {

class CameraOptions {
public:
    // Registers the options on `cmd`; the object must outlive the parse.
    void add_to(CLI::App& cmd);
    // After parsing: what the options ask for (an empty request when none was given).
    CameraRequest request() const;

private:
    std::string position_, target_, up_, view_;
    double fov_ = 0.0, azimuth_ = 0.0, elevation_ = 0.0;
    uint32_t index_ = 0;
    CLI::Option* fov_option_ = nullptr;
    CLI::Option* index_option_ = nullptr;
};

}  // namespace lambert
