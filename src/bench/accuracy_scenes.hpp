// The fixed scenes of `lambert bench accuracy`: ellipsoids and boxes under non-uniform scale (and
// shear), lit by several coloured lights, and a specular ellipsoid at three shininesses. Each scene is described once, analytically: the
// renderer gets it tessellated (tessellate), the reference ray-casts the same shapes in double
// (accuracy_reference.hpp), so neither side sees the other's geometry.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "math/camera.hpp"
#include "scene/scene.hpp"

namespace lambert::bench {

enum class Shape {
    Ellipsoid,  // the unit sphere under `model`
    Box         // the cube [-1,1]^3 under `model` (a parallelepiped when the model shears)
};

struct BenchObject {
    Shape shape = Shape::Ellipsoid;
    glm::dmat4 model{1.0};  // object -> world, double
    Material material;      // Material::colored(c) for the lecture's scenes
};

struct BenchScene {
    std::string name;
    std::vector<BenchObject> objects;
    Lighting lighting;
    Camera camera;
    glm::dvec3 background{0.0};
    // False for the specular scenes: only the tessellation sweep of per-fragment and per-vertex
    // shading runs there (config_grid), not the normal-method comparison.
    bool normal_methods = true;
};

// The scenes, in report order: "ellipsoid" (one rotated, non-uniformly scaled sphere: the
// normal-matrix case), "mixed" (two ellipsoids, a rotated cuboid and a sheared box), and
// "specular-8", "specular-32", "specular-128" (the ellipsoid with a Blinn-Phong highlight of that
// shininess from a directional and a point light, local viewer). Every transform is General
// (variant `full` when chosen automatically).
std::vector<BenchScene> bench_scenes();

// The Scene the renderer draws: each ellipsoid a UV sphere of `segments` x segments/2 (segments
// >= 4), each box lambert's cube mesh. One-sided, back faces culled.
Scene tessellate(const BenchScene& scene, uint32_t segments);

// Triangles the renderer draws for `scene` (index count / 3 over all draws).
uint64_t triangle_count(const Scene& scene);

}  // namespace lambert::bench
