#include "bench/perf_scenes.hpp"

#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "scene/procedural.hpp"

namespace lambert::bench {
namespace {

Lighting standard_lighting() {
    Lighting l;
    l.ambient = glm::dvec3(0.15);
    l.lights.push_back(Light::directional(glm::dvec3(-0.4, 0.6, 0.7), glm::dvec3(0.85)));
    return l;
}

uint32_t rings_for(uint32_t triangles) {
    // make_sphere(2r, r) has 2 * 2r * (r - 1) triangles.
    uint32_t r = 2;
    while (uint64_t(4) * r * (r - 1) < triangles) ++r;
    return r;
}

}  // namespace

Scene clear_scene() {
    Scene s;
    s.name = "clear";
    s.lighting = standard_lighting();
    s.background = glm::dvec3(0.1, 0.1, 0.12);
    return s;
}

Scene sphere_scene(uint32_t triangles) {
    Scene s = clear_scene();
    s.name = "sphere";
    const uint32_t r = rings_for(triangles);
    s.meshes.push_back(make_sphere(2 * r, r));
    s.draws.push_back(Draw{0, glm::dmat4(1.0), Material::colored(glm::dvec3(0.8, 0.7, 0.6)), false});
    s.camera.eye = glm::dvec3(0.0, 0.0, 3.0);
    s.camera.z_near = 0.5;
    s.camera.z_far = 10.0;
    return s;
}

std::vector<TermScene> term_scenes(uint32_t triangles) {
    const Scene base = sphere_scene(triangles);
    std::vector<TermScene> out;
    out.push_back({"lecture", base});
    Scene s = base;
    s.draws[0].material.specular = glm::dvec3(0.5);
    s.draws[0].material.shininess = 32.0;
    out.push_back({"specular", s});
    Light point;
    point.type = LightType::Point;
    point.position = {-1.5, 2.0, 2.5};
    point.attenuation = {1.0, 0.1, 0.02};
    point.diffuse = point.specular = glm::dvec3(0.85);
    s = base;
    s.lighting.lights = {point};
    out.push_back({"point", s});
    Light spot = point;
    spot.type = LightType::Spot;
    spot.spot_direction = -point.position;
    spot.spot_cutoff = 30.0;
    spot.spot_exponent = 8.0;
    s.lighting.lights = {spot};
    out.push_back({"spot", s});
    s = base;
    s.draws[0].material.emission = {0.05, 0.04, 0.03};
    out.push_back({"emission", s});
    s = base;
    s.lighting.lights.clear();
    for (int i = 0; i < 8; ++i) {
        const double a = 2.0 * 3.14159265358979 * i / 8.0;
        s.lighting.lights.push_back(Light::directional({std::cos(a), 0.5, std::sin(a) + 0.5}, glm::dvec3(0.12)));
    }
    out.push_back({"8 lights", s});
    return out;
}

Scene sphere_grid_scene(uint32_t side, uint32_t triangles_each) {
    Scene s = clear_scene();
    s.name = "sphere grid";
    const uint32_t r = rings_for(triangles_each);
    s.meshes.push_back(make_sphere(2 * r, r));
    for (uint32_t i = 0; i < side; ++i)
        for (uint32_t j = 0; j < side; ++j) {
            const glm::dmat4 m = glm::translate(glm::dmat4(1.0), glm::dvec3(3.0 * i, 0.0, -3.0 * j));
            s.draws.push_back(Draw{0, m, Material::colored(glm::dvec3(0.8, 0.7, 0.6)), false});
        }
    // At the grid's corner looking down its first column and turned away from the rest: the
    // first column is visible (its far end partly), the others are outside or behind the eye.
    s.camera.eye = glm::dvec3(1.5, 1.0, 3.0);
    s.camera.target = glm::dvec3(-4.5, 0.0, -5.0);
    s.camera.z_near = 0.1;
    s.camera.z_far = 1000.0;
    return s;
}

}  // namespace lambert::bench
