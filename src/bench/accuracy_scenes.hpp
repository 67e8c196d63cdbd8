// The fixed scenes of `lambert bench accuracy`: ellipsoids and boxes under non-uniform scale (and
// shear), lit by several coloured lights, a specular ellipsoid at three shininesses, and a
// textured floor at three grazing angles. Each scene is described once, analytically: the
// renderer gets it tessellated (tessellate), the reference ray-casts the same shapes in double
// (accuracy_reference.hpp), so neither side sees the other's geometry.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "bench/accuracy_texture.hpp"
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
    // The textured floor (then `objects` is empty): its configurations are the texture filters
    // (filter_grid), its reference the footprint integral (accuracy_footprint.hpp).
    std::optional<TexturedPlane> plane;
};

// The scenes, in report order: "ellipsoid" (one rotated, non-uniformly scaled sphere: the
// normal-matrix case), "mixed" (two ellipsoids, a rotated cuboid and a sheared box), and
// "specular-8", "specular-32", "specular-128" (the ellipsoid with a Blinn-Phong highlight of that
// shininess from a directional and a point light, local viewer). Every transform is General
// (variant `full` when chosen automatically). Then "floor-60", "floor-80", "floor-85": the
// textured floor with the view axis 60, 80 and 85 degrees from its normal (textured_floor).
std::vector<BenchScene> bench_scenes();

// The textured floor seen from distance 1 along a direction `angle_degrees` from its normal
// (0: head on), camera right axis = +x, the target (the origin, where u = v = 0 and a texel corner
// lies) at the frame's centre. The texture's scale makes one pixel of a frame `nominal_height`
// high span `texels_per_pixel` texels along s at the target; at 0 degrees the mapping is affine,
// so pixel and texel edges line up when that is a whole number or its inverse. The angle plus
// half the field of view must stay below 90 degrees (the floor fills the frame): the drawn
// rectangle covers the frame at aspect ratios up to 2. One directional light and ambient light,
// no specular: the lit checker stays below 1.
BenchScene textured_floor(const std::string& name, double angle_degrees, double fov_y_degrees,
                          double texels_per_pixel, uint32_t nominal_height);

// The Scene the renderer draws for a textured-floor scene, its texture sampled with `filter`.
Scene textured_scene(const BenchScene& scene, Filter filter);

// The Scene the renderer draws: each ellipsoid a UV sphere of `segments` x segments/2 (segments
// >= 4), each box lambert's cube mesh. One-sided, back faces culled.
Scene tessellate(const BenchScene& scene, uint32_t segments);

// Triangles the renderer draws for `scene` (index count / 3 over all draws).
uint64_t triangle_count(const Scene& scene);

}  // namespace lambert::bench
