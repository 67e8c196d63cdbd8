#include "scene/camera_request.hpp"

#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>
#include <nlohmann/json.hpp>

#include "scene/bounds.hpp"
#include "scene/default_light.hpp"

namespace lambert {
namespace {

[[noreturn]] void fail(const std::string& what) { throw CameraRequestError(what); }

std::string number(double v) { return nlohmann::json(v).dump(); }  // shortest form that reads back exactly

std::string triple(const glm::dvec3& v) { return number(v.x) + "," + number(v.y) + "," + number(v.z); }

bool finite(const glm::dvec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

// Whether a and b (neither zero) point along one line, to within rounding.
bool parallel(const glm::dvec3& a, const glm::dvec3& b) {
    return !(glm::length(glm::cross(glm::normalize(a), glm::normalize(b))) > 1e-9);
}

// v turned by `radians` about the unit `axis`, right-handed (Rodrigues' formula).
glm::dvec3 turned(const glm::dvec3& v, const glm::dvec3& axis, double radians) {
    const double c = std::cos(radians), s = std::sin(radians);
    return v * c + glm::cross(axis, v) * s + axis * glm::dot(axis, v) * (1.0 - c);
}

double radians(double degrees) { return degrees * std::numbers::pi / 180.0; }

// The camera of --camera-index n, checked: a perspective camera with a usable lens and axes. Its
// target lies on the view axis at the depth of the bounds' centre (or as far away as the centre
// when the centre is behind it), which is what --azimuth and --elevation turn about.
Camera file_camera(const Scene& scene, uint32_t n, const Bounds& bounds) {
    const std::string option = "--camera-index " + std::to_string(n);
    if (scene.cameras.empty()) fail(option + ": " + scene.name + " defines no camera");
    if (n >= scene.cameras.size())
        fail(option + ": " + scene.name + " defines " + std::to_string(scene.cameras.size()) + " camera" +
             (scene.cameras.size() == 1 ? " (index 0)" : "s (indices 0 to " + std::to_string(scene.cameras.size() - 1) + ")"));
    const FileCamera& fc = scene.cameras[n];
    const std::string label = option + (fc.name.empty() ? "" : " (\"" + fc.name + "\")");
    if (fc.orthographic) fail(label + " is an orthographic camera; lambert renders perspective projections only");
    if (!finite(fc.eye) || !finite(fc.forward) || !finite(fc.up) || !(glm::length(fc.forward) > 0.5) ||
        !(glm::length(fc.up) > 0.5) || parallel(fc.forward, fc.up))
        fail(label + ": its node's transform leaves no usable view direction and up vector");
    if (!(fc.fov_y_degrees >= 1.0 && fc.fov_y_degrees <= 170.0))
        fail(label + ": its vertical field of view (" + number(fc.fov_y_degrees) + " degrees) is outside 1 to 170 degrees");
    if (!(fc.z_near > 0.0 && std::isfinite(fc.z_near))) fail(label + ": znear must be a positive number");
    if (!(fc.z_far > fc.z_near)) fail(label + ": zfar must be greater than znear");
    Camera cam;
    cam.eye = fc.eye;
    const glm::dvec3 to_centre = bounds.centre() - fc.eye;
    double d = glm::dot(to_centre, fc.forward);
    if (!(d > 0.0)) d = glm::length(to_centre);
    if (!(d > 0.0) || !std::isfinite(d)) d = 1.0;
    cam.target = fc.eye + fc.forward * d;
    cam.up = fc.up;
    cam.fov_y_degrees = fc.fov_y_degrees;
    cam.z_near = fc.z_near;
    cam.z_far = fc.z_far;
    return cam;
}

}  // namespace

std::optional<NamedView> parse_named_view(std::string_view name) {
    if (name == "front") return NamedView::Front;
    if (name == "back") return NamedView::Back;
    if (name == "left") return NamedView::Left;
    if (name == "right") return NamedView::Right;
    if (name == "top") return NamedView::Top;
    if (name == "bottom") return NamedView::Bottom;
    if (name == "iso") return NamedView::Iso;
    return std::nullopt;
}

ViewAxes view_axes(NamedView view) {
    const glm::dvec3 y(0.0, 1.0, 0.0);
    switch (view) {
        case NamedView::Front: return {{0.0, 0.0, 1.0}, y};
        case NamedView::Back: return {{0.0, 0.0, -1.0}, y};
        case NamedView::Left: return {{-1.0, 0.0, 0.0}, y};
        case NamedView::Right: return {{1.0, 0.0, 0.0}, y};
        case NamedView::Top: return {{0.0, 1.0, 0.0}, {0.0, 0.0, -1.0}};
        case NamedView::Bottom: return {{0.0, -1.0, 0.0}, {0.0, 0.0, 1.0}};
        case NamedView::Iso: break;
    }
    return {glm::normalize(glm::dvec3(1.0, 1.0, 1.0)), y};
}

void apply_camera_request(Scene& scene, const CameraRequest& r, double aspect) {
    if (r.empty()) return;
    if (r.view) {
        const char* other = r.position ? "--camera-position" : r.target ? "--camera-target" : r.file_camera ? "--camera-index" : nullptr;
        if (other) fail(std::string("--view fits a camera to the scene; it cannot be combined with ") + other);
    }
    if (r.fov_y_degrees && !(*r.fov_y_degrees >= 1.0 && *r.fov_y_degrees <= 170.0))
        fail("--fov: must be in [1, 170] degrees, got " + number(*r.fov_y_degrees));
    for (const auto& [v, name] : {std::pair{&r.position, "--camera-position"}, std::pair{&r.target, "--camera-target"},
                                  std::pair{&r.up, "--camera-up"}})
        if (*v && !finite(**v)) fail(std::string(name) + ": every coordinate must be a finite number");
    if (r.up && glm::length(*r.up) == 0.0) fail("--camera-up must not be the zero vector");
    if (!std::isfinite(r.azimuth_degrees) || !std::isfinite(r.elevation_degrees))
        fail("--azimuth and --elevation must be finite numbers");
    const std::optional<Bounds> bounds = world_bounds(scene);
    if (!bounds) fail("the camera options need something to look at, and " + scene.name + " draws nothing");

    const Camera before = scene.camera;
    // 1. The base, and whether it is a fitted camera.
    Camera cam = r.file_camera ? file_camera(scene, *r.file_camera, *bounds) : scene.camera;
    bool fitted = !r.file_camera && scene.fit_direction.has_value();
    glm::dvec3 dir = fitted ? *scene.fit_direction : cam.eye - cam.target;  // target -> eye
    // 2. A named view.
    if (r.view) {
        const ViewAxes axes = view_axes(*r.view);
        dir = axes.direction;
        cam.up = axes.up;
        fitted = true;
    }
    // 3. The fields given.
    if (r.fov_y_degrees) cam.fov_y_degrees = *r.fov_y_degrees;
    if (r.up) cam.up = *r.up;
    bool moved = false;
    if (r.position || r.target) {
        cam.eye = r.position.value_or(cam.eye);
        cam.target = r.target.value_or(cam.target);
        if (cam.eye == cam.target)
            fail("the camera's position and target are the same point (" + triple(cam.eye) + "): give --camera-position "
                 "and --camera-target apart");
        dir = cam.eye - cam.target;
        fitted = false;
        moved = true;
    }
    // 4. Turns about the target.
    if (r.azimuth_degrees != 0.0 || r.elevation_degrees != 0.0) {
        const glm::dvec3 up = glm::normalize(cam.up);
        if (r.azimuth_degrees != 0.0) dir = turned(dir, up, radians(r.azimuth_degrees));
        if (r.elevation_degrees != 0.0) {
            if (parallel(dir, up))
                fail("--elevation: the camera looks along its up vector, so there is no right axis to turn about; give "
                     "--camera-up");
            dir = turned(dir, glm::normalize(glm::cross(dir, up)), radians(r.elevation_degrees));
        }
        moved = true;
    }
    if (parallel(dir, cam.up)) {
        if (r.elevation_degrees != 0.0)
            fail("--elevation " + number(r.elevation_degrees) + " turns the view onto the camera's up vector " + triple(cam.up) +
                 " (looking straight down or up needs another up: --view top or bottom, or --camera-up)");
        fail("the camera's up vector " + triple(cam.up) + " is parallel to its view direction " + triple(-dir) +
             ": give a --camera-up across the view");
    }
    // 5. Fit again, or place the planes.
    if (fitted) {
        cam = fit_camera(*bounds, dir, cam.up, cam.fov_y_degrees, aspect);
        scene.fit_direction = dir;
    } else {
        scene.fit_direction.reset();
        if (r.azimuth_degrees != 0.0 || r.elevation_degrees != 0.0) cam.eye = cam.target + dir;
        if (moved) {
            cam.z_far = std::numeric_limits<double>::infinity();
            cam.z_near = near_plane_for(*bounds, cam.eye, cam.target - cam.eye);
        }
    }
    scene.camera = cam;
    if (scene.default_light && !scene.lighting.lights.empty())  // it keeps its place relative to the camera
        scene.lighting.lights.front() = turned_with_camera(scene.lighting.lights.front(), before, cam);
}

std::string camera_json(const Camera& c) {
    const auto array = [](const glm::dvec3& v) { return "[" + number(v.x) + ", " + number(v.y) + ", " + number(v.z) + "]"; };
    std::string s = "{\"eye\": " + array(c.eye) + ", \"target\": " + array(c.target) + ", \"up\": " + array(c.up) +
                    ", \"fov_y\": " + number(c.fov_y_degrees) + ", \"near\": " + number(c.z_near);
    if (std::isfinite(c.z_far)) s += ", \"far\": " + number(c.z_far);
    return s + "}";
}

}  // namespace lambert
