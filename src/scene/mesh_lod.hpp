// Level of detail by simplification (`--lod-error PX`, docs/performance.md#level-of-detail):
// each drawn mesh is simplified once, before upload, by meshoptimizer's edge-collapse
// simplifier (meshopt_simplify) to the largest object-space error that keeps PX pixels of
// geometric deviation on screen for every draw of the mesh. Opt-in: without the option nothing
// here runs and the scene is drawn exactly as it was loaded.
//
// The screen-space bound, per draw: a displacement of length e (world units) at a point that
// is visible from the camera (in front of the near plane, inside the field of view) moves its
// image by at most pixels_per_world_unit · e pixels, to first order in e / depth. The mesh's
// object-space error e_obj becomes at most stretch(model) · e_obj in world space. The allowed
// object-space error of a draw is PX / (pixels_per_world_unit · stretch); a mesh drawn several
// times takes the smallest any of its draws allows. What meshoptimizer then keeps to that error
// is its own quadric estimate of the deviation (the root of a weighted mean, over the planes of
// the original triangles a kept vertex stands for, weighted by the triangles' size, of its squared
// distance to them), not a maximum over the surface: the deviation that reaches the image is measured by `bench accuracy` and bounded on a
// sphere by tests/test_lod.cpp. Colour error is not bounded at all.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "math/camera.hpp"
#include "scene/scene.hpp"

namespace lambert {

// Where the frames of a run are seen from: `camera` alone (render, the viewer's first view), or,
// with `turntable`, the camera turned by any angle about the line through its target along its
// up vector (render --frames: camera.hpp's turntable).
struct LodView {
    Camera camera;
    Extent extent;
    bool turntable = false;
};

// An upper bound on the pixels that one world unit of displacement covers in the image, at any
// visible point of the convex hull of `corners` (a transformed box), for any frame of `view`.
// With f = height / (2 tan(fov_y / 2)), tx = tan(fov_x / 2), ty = tan(fov_y / 2) and
// k = sqrt(1 + tx² + ty²): the image of a displacement at depth z and distance d is at most
// f · d / z² times its length, d / z ≤ k inside the field of view and z ≥ the near plane. One
// camera: f · k / max(z_near, the smallest depth of a corner). Turntable: f · k² / max(d_min,
// k · z_near), d_min the smallest distance between the eye's circle and the corners' bounding
// sphere.
double pixels_per_world_unit(const LodView& view, const std::array<glm::dvec3, 8>& corners);

// An upper bound on |A v| / |v| for the linear part A of `model`: the square root of the largest
// absolute row sum of AᵀA (exact for a rotation times a uniform scale).
double largest_stretch(const glm::dmat4& model);

struct LodMesh {
    std::string name;
    uint64_t triangles_before = 0;
    uint64_t triangles_after = 0;  // equal to before when the mesh was kept as it was
    bool drawn = false;            // a draw uses the mesh (a mesh no draw uses is left alone)
    uint32_t draws = 0;            // how many draws use it
    double allowed_error = 0.0;    // object-space units: the smallest error any of its draws allows
    double estimated_error = 0.0;  // meshoptimizer's estimate for the result, object-space units
};

// Simplifies every drawn mesh of `scene` for `px` pixels of deviation in `view` (see above),
// one entry per mesh, in order. `px` must be > 0 and finite (std::invalid_argument otherwise).
//
// Only the index buffer shrinks: every kept vertex keeps its position, normal, colour and uv,
// vertices with bitwise-equal attributes count as one, and where the simplifier removes nothing
// the mesh is left exactly as it was. A faceted mesh (each triangle its own three vertices with
// the triangle's normal: OBJ without normals, make_flat) is simplified on its positions welded
// and faceted again (make_flat), so its normals are those of the simplified triangles; a corner's
// colour and uv are then those of the first vertex at its position. A mesh the simplifier would
// remove whole (smaller than the bound) is kept as loaded too. Everything downstream (the
// closed-mesh analysis, vertex-cache order, bounds) sees the simplified mesh.
std::vector<LodMesh> simplify_for_lod(Scene& scene, double px, const LodView& view);

}  // namespace lambert
