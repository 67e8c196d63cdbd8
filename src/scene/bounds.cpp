#include "scene/bounds.hpp"

#include <algorithm>
#include <cmath>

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

Camera fit_camera(const Bounds& bounds, glm::dvec3 direction, glm::dvec3 up, double fov_y_degrees, double aspect) {
    const double radius = std::max(0.5 * glm::length(bounds.hi - bounds.lo), 1e-12 * (1.0 + glm::length(bounds.centre())));
    const double half_y = 0.5 * glm::radians(fov_y_degrees);
    const double half_x = std::atan(std::tan(half_y) * aspect);
    const double distance = radius / std::sin(std::min(half_x, half_y)) * 1.05;
    Camera cam;
    cam.target = bounds.centre();
    cam.eye = cam.target + glm::normalize(direction) * distance;
    cam.up = up;
    cam.fov_y_degrees = fov_y_degrees;
    cam.z_near = std::max(distance - 1.5 * radius, distance * 1e-4);
    cam.z_far = distance + 1.5 * radius;
    return cam;
}

}  // namespace lambert
