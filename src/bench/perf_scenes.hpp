// Procedural scenes for `bench perf`: lit spheres of a given triangle count, a grid of spheres
// that mostly lies outside the view (for frustum culling), all with the same lighting.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "scene/scene.hpp"

namespace lambert::bench {

// Background only: the clear-and-readback floor.
Scene clear_scene();
// One unit sphere of at least `triangles` triangles (segments = 2 * rings), filling most of the
// view, ambient 0.15 and one white light.
Scene sphere_scene(uint32_t triangles);
// The lighting variants of `bench perf`'s term rows, each sphere_scene(triangles) with one
// change: "lecture" (unchanged: ambient + one directional diffuse), "specular" (+ a Blinn-Phong
// highlight, shininess 32, local viewer), "point" (a point light with attenuation instead of the
// directional one), "spot" (a spot light with a GL cone and exponent instead), "emission"
// (+ an emitting material), "8 lights" (8 directional diffuse lights instead of 1).
struct TermScene {
    std::string name;
    Scene scene;
};
std::vector<TermScene> term_scenes(uint32_t triangles);
// `side` x `side` spheres of ~`triangles_each` triangles on a plane; the camera sees the corner
// of the grid, so most spheres are outside the view and a few are partly visible.
Scene sphere_grid_scene(uint32_t side, uint32_t triangles_each);
// triangle_count(scene) is bench/accuracy_scenes.hpp's.

}  // namespace lambert::bench
