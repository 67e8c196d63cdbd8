#include "math/camera.hpp"

#include <cmath>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/matrix.hpp>

namespace lambert {

glm::dmat4 view_rotation(const Camera& cam) {
    return glm::lookAt(glm::dvec3(0.0), cam.target - cam.eye, cam.up);
}

glm::dmat4 projection(const Camera& cam, double aspect) {
    glm::dmat4 p = glm::perspective(glm::radians(cam.fov_y_degrees), aspect, cam.z_near, cam.z_far);
    p[1][1] = -p[1][1];  // Vulkan's framebuffer y points down
    return p;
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
    const glm::dmat4 inv = glm::inverse(projection(cam, extent.aspect()) * view_rotation(cam));
    glm::dvec4 near_p = inv * glm::dvec4(ndc_x, ndc_y, 0.0, 1.0);
    glm::dvec4 far_p = inv * glm::dvec4(ndc_x, ndc_y, 1.0, 1.0);
    const glm::dvec3 a = glm::dvec3(near_p) / near_p.w;
    const glm::dvec3 b = glm::dvec3(far_p) / far_p.w;
    return Ray{cam.eye, glm::normalize(b - a)};
}

}  // namespace lambert
