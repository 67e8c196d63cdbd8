// The depth part of the stability suite: which float depths two parallel surfaces get, and
// whether the nearer one wins the depth test, under the conventional mapping lambert used before
// (depth 0 at near, 1 at far, LESS, cleared to 1) and reverse-Z (1 at near, 0 at far, GREATER,
// cleared to 0), with a finite or an infinite far plane.
//
// The surfaces are the GPU test's (tests/test_depth_precision.cpp): two squares facing a camera
// at the origin that looks down -z, the nearer at `distance`, the farther at
// distance * (1 + gap). Their depths are computed as the GPU does, in float: the camera-relative
// model matrix and view_proj converted to float, clip = view_proj * (model * vertex), depth =
// clip.z / clip.w. A pair is resolved when the nearer surface passes the compare against the
// cleared depth and against the farther one (strictly, so the order of the two draws does not
// matter).
//
// The theoretical bound is the float's spacing over the mapping: the relative gap at which the
// depth d(z) moves by one float step, ulp(d(z)) / (z |d'(z)|), and at least the relative
// spacing of the float distance itself, ulp(z) / z (the vertex positions are floats).
#pragma once

#include <string>
#include <vector>

#include "math/camera.hpp"

namespace lambert::analysis {

inline constexpr double kDepthDistances[] = {1e-2, 1e-1, 1.0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7};
inline constexpr double kDepthGaps[] = {1e-2, 1e-3, 1e-4, 1e-5, 1e-6, 1e-7};
inline constexpr double kDepthNears[] = {1e-3, 1e-2, 1e-1, 1.0};
inline constexpr double kDepthFiniteFar = 1e8;  // beyond every distance of the table

const char* to_string(DepthMapping m);

// The camera of the depth cases: at the origin, looking down -z, 45 degrees vertically.
Camera depth_camera(double z_near, double z_far);

// The model matrix of the square (mesh: x, y in [-1, 1], z = 0) `distance` in front of `cam`
// (depth_camera), large enough to cover the whole image at `aspect`.
glm::dmat4 depth_square(const Camera& cam, double aspect, double distance);

// The float depth the GPU computes at `vertex` (model space) of a square drawn with `model`.
float emulated_depth(DepthMapping m, const Camera& cam, double aspect, const glm::dmat4& model, glm::vec3 vertex);

// Whether the nearer square wins every pixel (every corner of it beats every corner of the
// farther one, and the cleared depth).
bool resolves(DepthMapping m, const Camera& cam, double aspect, double distance, double gap);

// max(ulp(d(z)) / (z |d'(z)|), ulp(z) / z) for the mapping's depth function d at z = distance.
double theoretical_gap(DepthMapping m, double z_near, double z_far, double distance);

struct DepthRow {
    DepthMapping mapping;
    double z_near = 0.0;
    double z_far = 0.0;      // +infinity: infinite far plane
    double distance = 0.0;
    double smallest = 0.0;   // the smallest gap of kDepthGaps resolved with every larger one; NaN: none
    double bound = 0.0;      // theoretical_gap
};

// Every mapping, near, far (kDepthFiniteFar and infinite) and distance >= near.
std::vector<DepthRow> run_depth_table(double aspect);

// One markdown table per near plane: distance, then the smallest resolved gap and the bound
// for each mapping and far plane.
std::string depth_table_markdown(const std::vector<DepthRow>& rows);

}  // namespace lambert::analysis
