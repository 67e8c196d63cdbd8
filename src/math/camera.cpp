#include "math/camera.hpp"

#include <cmath>
#include <limits>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/matrix.hpp>

namespace lambert {

glm::dmat4 view_rotation(const Camera& cam) {
    return glm::lookAt(glm::dvec3(0.0), cam.target - cam.eye, cam.up);
}

glm::dmat4 projection(const Camera& cam, double aspect, DepthMapping mapping) {
    const double n = cam.z_near, f = cam.z_far;
    glm::dmat4 p;
    if (mapping == DepthMapping::Conventional && !std::isinf(f)) {
        p = glm::perspective(glm::radians(cam.fov_y_degrees), aspect, n, f);  // exactly the old matrix
    } else {
        // x, y and w exactly as glm::perspective has them (they do not depend on n or f); clip
        // z = a * z_eye + b with w = -z_eye, so depth = a * z_eye / (-z_eye) + b / (-z_eye).
        p = glm::perspective(glm::radians(cam.fov_y_degrees), aspect, 1.0, 2.0);
        const double r = std::isinf(f) ? 0.0 : n / f;  // written with n / f: no overflow for huge planes
        if (mapping == DepthMapping::Reverse) {
            // depth = n (f - z) / (z (f - n)): 1 at z = n, 0 at z = f; n / z when f is infinite.
            p[2][2] = r / (1.0 - r);
            p[3][2] = n / (1.0 - r);
        } else {
            // Conventional with an infinite far plane: depth = 1 - n / z.
            p[2][2] = -1.0;
            p[3][2] = -n;
        }
    }
    p[1][1] = -p[1][1];  // Vulkan's framebuffer y points down
    return p;
}

double view_distance(const Camera& cam, double depth) {
    const double r = std::isinf(cam.z_far) ? 0.0 : cam.z_near / cam.z_far;
    const double q = depth * (1.0 - r) + r;
    return q > 0.0 ? cam.z_near / q : std::numeric_limits<double>::infinity();
}

glm::dmat4 camera_relative(const Camera& cam, const glm::dmat4& model) {
    glm::dmat4 m = model;
    m[3] = glm::dvec4(glm::dvec3(model[3]) - cam.eye * model[3][3], model[3][3]);
    return m;
}

Camera turntable(const Camera& cam, double angle_radians) {
    Camera c = cam;
    if (angle_radians == 0.0) return c;  // exactly the input: frame 0 equals a plain render
    const glm::dmat4 r = glm::rotate(glm::dmat4(1.0), angle_radians, glm::normalize(cam.up));
    c.eye = cam.target + glm::dvec3(r * glm::dvec4(cam.eye - cam.target, 0.0));
    return c;
}

Ray pixel_ray(const Camera& cam, Extent extent, double px, double py) {
    const double ndc_x = 2.0 * px / extent.width - 1.0;
    const double ndc_y = 2.0 * py / extent.height - 1.0;
    // The eye-space direction that projects to (ndc_x, ndc_y): x / -z = ndc_x / p00 and
    // y / -z = ndc_y / p11, taken back to world space by the rotation's transpose (its inverse).
    const glm::dmat4 p = projection(cam, extent.aspect());
    const glm::dvec3 eye_dir(ndc_x / p[0][0], ndc_y / p[1][1], -1.0);
    const glm::dmat3 to_world = glm::transpose(glm::dmat3(view_rotation(cam)));
    return Ray{cam.eye, glm::normalize(to_world * eye_dir)};
}

}  // namespace lambert
