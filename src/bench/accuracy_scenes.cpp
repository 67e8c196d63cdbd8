#include "bench/accuracy_scenes.hpp"

#include <cmath>
#include <stdexcept>

#include <glm/trigonometric.hpp>

#include "math/model_stack.hpp"
#include "math/reference_camera.hpp"
#include "scene/procedural.hpp"

namespace lambert::bench {
namespace {

// Three directional lights of different colours and directions (sum of diffuse below 1 per
// channel, so the clamp rarely hides an error).
Lighting three_lights() {
    Lighting l;
    l.ambient = {0.1, 0.1, 0.1};
    l.lights.push_back(Light::directional(glm::dvec3(0.6, 0.7, 0.4), {0.55, 0.5, 0.45}));
    l.lights.push_back(Light::directional(glm::dvec3(-0.8, 0.2, 0.5), {0.2, 0.25, 0.35}));
    l.lights.push_back(Light::directional(glm::dvec3(0.1, -0.6, 0.8), {0.15, 0.12, 0.1}));
    return l;
}

BenchScene ellipsoid_scene() {
    BenchScene s;
    s.name = "ellipsoid";
    ModelStack stack;  // the ellipsoid of tests/test_ellipsoid.cpp
    stack.rotate(0.5, {0.3, 1.0, 0.2});
    stack.scale({1.6, 0.6, 1.0});
    stack.rotate(-0.7, {1.0, 0.0, 0.4});
    s.objects.push_back({Shape::Ellipsoid, stack.top(), Material::colored({0.9, 0.7, 0.5})});
    s.lighting = three_lights();
    s.camera.eye = {0.0, 0.4, 4.0};
    s.camera.target = {0.0, 0.0, 0.0};
    return s;
}

BenchScene mixed_scene() {
    BenchScene s;
    s.name = "mixed";
    ModelStack stack;
    auto add = [&](Shape shape, glm::dvec3 color, auto&& transform) {
        stack.push();
        transform(stack);
        s.objects.push_back({shape, stack.top(), Material::colored(color)});
        stack.pop();
    };
    add(Shape::Ellipsoid, {0.9, 0.6, 0.45}, [](ModelStack& m) {
        m.translate({-1.5, 0.35, 0.0});
        m.rotate(0.5, {0.3, 1.0, 0.2});
        m.scale({1.1, 0.45, 0.7});
        m.rotate(-0.7, {1.0, 0.0, 0.4});
    });
    add(Shape::Ellipsoid, {0.5, 0.75, 0.9}, [](ModelStack& m) {
        m.translate({1.6, 0.45, -0.6});
        m.rotate(1.1, {1.0, 0.2, 0.0});
        m.scale({0.45, 1.1, 0.6});
    });
    add(Shape::Box, {0.7, 0.85, 0.55}, [](ModelStack& m) {  // a rotated cuboid
        m.translate({-0.3, -0.95, 0.7});
        m.rotate(0.6, {0.0, 1.0, 0.0});
        m.rotate(0.25, {1.0, 0.0, 0.0});
        m.scale({0.9, 0.3, 0.5});
    });
    add(Shape::Box, {0.85, 0.8, 0.8}, [](ModelStack& m) {  // rotation after scale after rotation: shear
        m.translate({1.0, -0.75, 1.1});
        m.rotate(0.4, {1.0, 1.0, 0.0});
        m.scale({0.35, 0.7, 0.3});
        m.rotate(0.7, {0.0, 0.3, 1.0});
    });
    s.lighting = three_lights();
    s.camera.eye = {0.0, 1.1, 5.2};
    s.camera.target = {0.0, -0.1, 0.0};
    return s;
}

// The ellipsoid with a white Blinn-Phong highlight: one directional and one point light (each
// with specular), local viewer; the diffuse kept low so that the highlight is rarely clipped.
BenchScene specular_scene(double shininess) {
    BenchScene s = ellipsoid_scene();
    s.name = "specular-" + std::to_string(int(shininess));
    Material& m = s.objects[0].material;
    m = Material::colored({0.6, 0.45, 0.3});
    m.specular = {0.5, 0.5, 0.5};
    m.shininess = shininess;
    s.lighting = Lighting{};
    s.lighting.ambient = {0.1, 0.1, 0.1};
    Light key = Light::directional(glm::dvec3(0.5, 0.6, 0.7), {0.5, 0.45, 0.4});
    key.specular = {0.8, 0.8, 0.8};
    s.lighting.lights.push_back(key);
    Light fill;
    fill.type = LightType::Point;
    fill.position = {-2.0, 1.0, 2.5};
    fill.attenuation = {1.0, 0.05, 0.01};
    fill.diffuse = {0.2, 0.25, 0.3};
    fill.specular = {0.5, 0.5, 0.5};
    s.lighting.lights.push_back(fill);
    s.lighting.viewer = ViewerModel::Local;
    s.normal_methods = false;
    return s;
}

}  // namespace

std::vector<BenchScene> bench_scenes() {
    // The field of view narrows with the angle so that the top of the frame stays on the floor
    // (2 degrees short of the horizon); one texel per pixel across the centre at 256 x 256.
    return {ellipsoid_scene(),
            mixed_scene(),
            specular_scene(8.0),
            specular_scene(32.0),
            specular_scene(128.0),
            textured_floor("floor-60", 60.0, 30.0, 1.0, 256),
            textured_floor("floor-80", 80.0, 16.0, 1.0, 256),
            textured_floor("floor-85", 85.0, 6.0, 1.0, 256)};
}

BenchScene textured_floor(const std::string& name, double angle_degrees, double fov_y_degrees, double texels_per_pixel,
                          uint32_t nominal_height) {
    if (!(angle_degrees >= 0.0 && angle_degrees + 0.5 * fov_y_degrees < 90.0))
        throw std::invalid_argument("textured_floor: the angle plus half the field of view must be below 90 degrees");
    BenchScene s;
    s.name = name;
    s.normal_methods = false;
    const double a = glm::radians(angle_degrees);
    s.camera.eye = {0.0, std::cos(a), std::sin(a)};
    s.camera.target = {0.0, 0.0, 0.0};
    s.camera.up = {0.0, 0.0, -1.0};  // right = +x at every angle, head on included
    s.camera.fov_y_degrees = fov_y_degrees;
    s.camera.z_near = 0.01;
    TexturedPlane p;
    p.texels = 64;
    p.square = 4;
    p.codes = {{{235, 190, 60}, {30, 60, 140}}};  // a warm yellow and a dark blue, far apart in every channel
    const double pixel = 2.0 * std::tan(0.5 * glm::radians(fov_y_degrees)) / nominal_height;  // at distance 1
    p.tile = p.texels / texels_per_pixel * pixel;
    // The rectangle under the frame's corners at aspect 2, with a margin.
    const Extent wide{2, 1};
    double x_max = 0.0, z_lo = 1e300, z_hi = -1e300;
    for (double px : {0.0, 2.0})
        for (double py : {0.0, 1.0}) {
            const Ray r = reference_ray(s.camera, wide, px, py);
            const glm::dvec3 at = r.origin - r.origin.y / r.direction.y * r.direction;
            x_max = std::max(x_max, std::abs(at.x));
            z_lo = std::min(z_lo, at.z);
            z_hi = std::max(z_hi, at.z);
        }
    p.half_width = 1.25 * x_max;
    p.z_min = z_lo - 0.25 * (z_hi - z_lo);
    p.z_max = z_hi + 0.25 * (z_hi - z_lo);
    s.plane = p;
    s.lighting.ambient = {0.2, 0.2, 0.2};
    s.lighting.lights.push_back(Light::directional(glm::dvec3(0.3, 0.9, 0.3), {0.7, 0.7, 0.7}));
    return s;
}

Scene textured_scene(const BenchScene& scene, Filter filter) {
    if (!scene.plane) throw std::invalid_argument("textured_scene: the scene has no textured floor");
    Scene s = floor_scene(*scene.plane, sampler_for(filter));
    s.name = scene.name;
    s.lighting = scene.lighting;
    s.camera = scene.camera;
    s.background = scene.background;
    return s;
}

Scene tessellate(const BenchScene& scene, uint32_t segments) {
    if (segments < 4) throw std::invalid_argument("tessellate: segments must be at least 4");
    Scene s;
    s.name = scene.name;
    s.meshes.push_back(make_sphere(segments, segments / 2));
    s.meshes.push_back(make_cube());
    for (const BenchObject& o : scene.objects)
        s.draws.push_back({o.shape == Shape::Ellipsoid ? 0u : 1u, o.model, o.material, false});
    s.lighting = scene.lighting;
    s.camera = scene.camera;
    s.background = scene.background;
    return s;
}

uint64_t triangle_count(const Scene& scene) {
    uint64_t n = 0;
    for (const Draw& d : scene.draws) n += scene.meshes.at(d.mesh).indices.size() / 3;
    return n;
}

}  // namespace lambert::bench
