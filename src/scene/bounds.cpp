#include "scene/bounds.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

namespace lambert {

std::optional<Bounds> world_bounds(const Scene& scene) {
    std::optional<Bounds> b;
    std::vector<std::optional<Bounds>> mesh_bounds(scene.meshes.size());
    for (std::size_t i = 0; i < scene.meshes.size(); ++i)
        for (const glm::vec3& p : scene.meshes[i].positions) {
            const glm::dvec3 q(p);
            if (!mesh_bounds[i]) mesh_bounds[i] = Bounds{q, q};
            mesh_bounds[i]->lo = glm::min(mesh_bounds[i]->lo, q);
            mesh_bounds[i]->hi = glm::max(mesh_bounds[i]->hi, q);
        }
    for (const Draw& d : scene.draws) {
        const auto& mb = mesh_bounds.at(d.mesh);
        if (!mb) continue;
        for (int corner = 0; corner < 8; ++corner) {
            const glm::dvec3 c((corner & 1) ? mb->hi.x : mb->lo.x, (corner & 2) ? mb->hi.y : mb->lo.y,
                               (corner & 4) ? mb->hi.z : mb->lo.z);
            const glm::dvec3 w(d.model * glm::dvec4(c, 1.0));
            if (!b) b = Bounds{w, w};
            b->lo = glm::min(b->lo, w);
            b->hi = glm::max(b->hi, w);
        }
    }
    return b;
}

double near_plane_for(const Bounds& bounds, glm::dvec3 eye, glm::dvec3 forward) {
    const glm::dvec3 f = glm::normalize(forward);
    double nearest = std::numeric_limits<double>::infinity();
    for (int corner = 0; corner < 8; ++corner) {
        const glm::dvec3 c((corner & 1) ? bounds.hi.x : bounds.lo.x, (corner & 2) ? bounds.hi.y : bounds.lo.y,
                           (corner & 4) ? bounds.hi.z : bounds.lo.z);
        nearest = std::min(nearest, glm::dot(c - eye, f));  // the box's depth is smallest at a corner
    }
    const double radius = 0.5 * glm::length(bounds.hi - bounds.lo);
    const double floor = 1e-5 * (glm::length(bounds.centre() - eye) + radius);
    const double n = std::max(0.99 * nearest, floor);
    return n > 0.0 ? n : 1e-12;  // a single point at the eye
}

Camera fit_camera(const Bounds& bounds, glm::dvec3 direction, glm::dvec3 up, double fov_y_degrees, double aspect) {
    const glm::dvec3 dir = glm::normalize(direction);  // from the target towards the eye
    const glm::dvec3 right = glm::normalize(glm::cross(-dir, up));
    const glm::dvec3 true_up = glm::cross(right, -dir);
    const double tan_y = std::tan(0.5 * glm::radians(fov_y_degrees));
    const double tan_x = tan_y * aspect;
    const glm::dvec3 centre = bounds.centre();

    // The eye sits at centre + d * dir. A corner p (relative to the centre) is at depth
    // d - p.dir in front of it and inside the image when |p.right| <= depth * tan_x and
    // |p.up| <= depth * tan_y, so the smallest d is the largest of those bounds over the corners.
    double d = 0.0;
    for (int corner = 0; corner < 8; ++corner) {
        const glm::dvec3 c((corner & 1) ? bounds.hi.x : bounds.lo.x, (corner & 2) ? bounds.hi.y : bounds.lo.y,
                           (corner & 4) ? bounds.hi.z : bounds.lo.z);
        const glm::dvec3 p = c - centre;
        const double along = glm::dot(p, dir);
        d = std::max({d, along + std::abs(glm::dot(p, right)) / tan_x, along + std::abs(glm::dot(p, true_up)) / tan_y});
    }
    d = std::max(d * 1.08, 1e-12 * (1.0 + glm::length(centre)));  // a small margin around the image
    if (!(d > 0.0)) d = 1.0;                                       // a single point
    Camera cam;
    cam.target = centre;
    cam.eye = centre + dir * d;
    cam.up = up;
    cam.fov_y_degrees = fov_y_degrees;
    cam.z_far = std::numeric_limits<double>::infinity();
    cam.z_near = near_plane_for(bounds, cam.eye, -dir);
    return cam;
}

}  // namespace lambert
