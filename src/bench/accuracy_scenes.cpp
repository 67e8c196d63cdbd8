#include "bench/accuracy_scenes.hpp"

#include <stdexcept>

#include "math/model_stack.hpp"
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
    return {ellipsoid_scene(), mixed_scene(), specular_scene(8.0), specular_scene(32.0), specular_scene(128.0)};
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
