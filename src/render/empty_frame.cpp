#include "render/empty_frame.hpp"

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>

namespace lambert {
namespace {

// All three clip-space corners beyond one of the frustum's planes (reverse-Z clip space:
// -w <= x, y <= w, the near plane at z = w, a finite far plane at z = 0).
bool outside(const glm::dvec4 (&c)[3], bool finite_far) {
    const auto all = [&](auto beyond) { return beyond(c[0]) && beyond(c[1]) && beyond(c[2]); };
    return all([](const glm::dvec4& v) { return v.x > v.w; }) || all([](const glm::dvec4& v) { return v.x < -v.w; }) ||
           all([](const glm::dvec4& v) { return v.y > v.w; }) || all([](const glm::dvec4& v) { return v.y < -v.w; }) ||
           all([](const glm::dvec4& v) { return v.z > v.w; }) ||  // nearer than the near plane, or behind the eye
           (finite_far && all([](const glm::dvec4& v) { return v.z < 0.0; }));
}

}  // namespace

EmptyFrameCauses empty_frame_causes(const Scene& scene, const Camera& camera, Extent extent) {
    EmptyFrameCauses r;
    const glm::dmat4 clip_from_world = projection(camera, extent.aspect()) * view_rotation(camera);
    const bool finite_far = std::isfinite(camera.z_far);
    for (const Draw& d : scene.draws) {
        const Mesh& mesh = scene.meshes.at(d.mesh);
        const glm::dmat4 clip = clip_from_world * camera_relative(camera, d.model);
        const bool mirrored = glm::determinant(glm::dmat3(d.model)) < 0.0;
        for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
            ++r.triangles;
            glm::dvec3 world[3];
            glm::dvec4 c[3];
            for (int k = 0; k < 3; ++k) {
                const glm::dvec4 p(glm::dvec3(mesh.positions.at(mesh.indices[t + k])), 1.0);
                world[k] = glm::dvec3(d.model * p);
                c[k] = clip * p;
            }
            if (outside(c, finite_far)) {
                ++r.outside_view;
                continue;
            }
            glm::dvec3 n = glm::cross(world[1] - world[0], world[2] - world[0]);  // front side: counter-clockwise
            if (!(glm::length(n) > 1e-12 * glm::length(world[1] - world[0]) * glm::length(world[2] - world[0]))) {
                ++r.no_area;
                continue;
            }
            if (mirrored) n = -n;
            if (!d.double_sided && !(glm::dot(n, camera.eye - world[0]) > 0.0)) ++r.facing_away;
            else ++r.too_small;
        }
    }
    return r;
}

std::string describe(const EmptyFrameCauses& c) {
    if (c.triangles == 0) return "the scene draws no triangle";
    struct Part {
        uint64_t n;
        const char* one;   // the phrase after the count, for one triangle
        const char* many;  // and for several
    };
    const Part parts[] = {
        {c.outside_view, "lies outside the view", "lie outside the view"},
        {c.no_area, "has no area (its corners lie on one line)", "have no area (their corners lie on one line)"},
        {c.facing_away, "faces away from the camera, and back faces of single-sided surfaces are culled",
         "face away from the camera, and back faces of single-sided surfaces are culled"},
        {c.too_small, "is in view and faces the camera but covers no pixel's sample point at this size",
         "are in view and face the camera but cover no pixel's sample point at this size"},
    };
    const char* hints[] = {": the camera looks past the scene (--explain prints the camera; --view front fits one to it)", "",
                           ": the model is seen from behind, or its faces wind clockwise (try --view back)",
                           " (try a larger --size)"};
    for (std::size_t i = 0; i < 4; ++i)
        if (parts[i].n == c.triangles)
            return (c.triangles == 1 ? "its 1 triangle " + std::string(parts[i].one)
                                     : "all " + std::to_string(c.triangles) + " triangles " + parts[i].many) +
                   hints[i];
    std::string s = "of its " + std::to_string(c.triangles) + " triangles";
    for (const Part& p : parts)
        if (p.n != 0) s += ", " + std::to_string(p.n) + " " + (p.n == 1 ? p.one : p.many);
    return s;
}

}  // namespace lambert
