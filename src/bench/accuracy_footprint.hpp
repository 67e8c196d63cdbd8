// The reference image of the textured floor (accuracy_texture.hpp), independent of the renderer:
// for each pixel, the average of the texture over the pixel's footprint on the plane (the box
// filter of the pixel's square, as a supersampled frame converges to), in linear light, then the
// scene's lighting and the 8-bit UNORM rounding the renderer's output gets.
//
// The integral is exact up to double rounding, not sampled:
// - The camera's right axis must be the plane's x axis (no roll, no yaw: std::invalid_argument
//   otherwise). Then every framebuffer row y meets the floor at one depth: t is constant along
//   the row and s is affine in x, so the row's average is the checker's along s from the hit of
//   (px, y) to that of (px + 1, y), in closed form (row_share).
// - Along y, the pixel is cut where t, or s at either side of the pixel, crosses a square's edge:
//   each is a projective function of y (a plane through a pinhole), so three ray casts fix it and
//   the cross ratio gives the crossing. Between cuts the row average is an affine function of y,
//   which a 2-point Gauss rule integrates exactly.
// Rays come from math/reference_camera.hpp and meet the plane y = 0 analytically, in double. The
// floor's lights must be directional and its material without specular or emission: then the
// shading of the average colour is the average of the shading, which is what is computed.
#pragma once

#include <cstdint>

#include "bench/accuracy_reference.hpp"
#include "bench/accuracy_texture.hpp"
#include "math/camera.hpp"

namespace lambert::bench {

// Share of colour 1 along texel row t between texel columns s0 and s1 (s0 != s1).
double row_share(const TexturedPlane& plane, double s0, double s1, double t);

// Share of colour 1 over pixel (px, py)'s square [px, px + 1] x [py, py + 1] seen through `camera`
// at `extent`. std::invalid_argument when a ray of the pixel misses the plane or the camera's
// right axis is not the plane's x axis.
double pixel_share(const TexturedPlane& plane, const Camera& camera, Extent extent, uint32_t px, uint32_t py);

// The reference of a scene with a `plane` (BenchScene::plane): every pixel Interior, its value
// the scene's lighting of the footprint's average colour times the material, clamped, and rounded
// to 8 bits last. std::invalid_argument as for pixel_share, and when the scene's lights or
// material break the conditions above.
ReferenceImage make_floor_reference(const BenchScene& scene, Extent extent);

}  // namespace lambert::bench
