#include "app/camera_options.hpp"

#include <CLI/CLI.hpp>

#include "app/number_option.hpp"

namespace lambert {

void CameraOptions::add_to(CLI::App& cmd) {
    cmd.add_option("--camera-position", position_, "Camera position X,Y,Z (world units)")->check(vec3_text());
    cmd.add_option("--camera-target", target_, "Point the camera looks at, X,Y,Z")->check(vec3_text());
    cmd.add_option("--camera-up", up_, "Camera up vector X,Y,Z")->check(vec3_text());
    fov_option_ = cmd.add_option("--fov", fov_, "Vertical field of view in degrees (1 to 170)")->check(number_in(1.0, 170.0));
    cmd.add_option("--view", view_, std::string("A camera fitted to the scene from one side: ") + kNamedViews +
                                        " (front: +Z towards the viewer, as glTF defines a model's front)")
        ->check(CLI::IsMember({"front", "back", "left", "right", "top", "bottom", "iso"}));
    cmd.add_option("--azimuth", azimuth_, "Turn the view about the up axis through the target, degrees (+90 from front: right)")
        ->check(number_in(-1e6, 1e6));
    cmd.add_option("--elevation", elevation_, "Raise the view about the camera's right axis, degrees (positive: from above)")
        ->check(number_in(-1e6, 1e6));
    index_option_ = cmd.add_option("--camera-index", index_, "Use camera N of the model file (glTF cameras, counted from 0)")
                        ->check(integer_in(0, 1 << 30));
}

CameraRequest CameraOptions::request() const {
    CameraRequest r;
    if (!position_.empty()) r.position = parse_vec3(position_);
    if (!target_.empty()) r.target = parse_vec3(target_);
    if (!up_.empty()) r.up = parse_vec3(up_);
    if (!view_.empty()) r.view = parse_named_view(view_);
    if (fov_option_ && fov_option_->count() > 0) r.fov_y_degrees = fov_;
    if (index_option_ && index_option_->count() > 0) r.file_camera = index_;
    r.azimuth_degrees = azimuth_;
    r.elevation_degrees = elevation_;
    return r;
}

}  // namespace lambert
