// The reference image of a bench scene, independent of the renderer: every shape ray-cast
// analytically in double (math/raycast.hpp), normal = normalize(M^-T n), the classic model in
// double (math/reference.hpp: the object's Material, the scene's whole Lighting, v from the camera
// for the local viewer), each value clamped to [0, 1]; kept in double (`linear`, for frames read
// back from a float colour target) and rounded to 8 bits last (`rgb`).
//
// Pixel classes:
//   Edge        the pixel's coverage is partial (its supersamples do not all hit the same
//               surface: object, and face of a box, or background) or its centre sees another
//               surface than one of its 4 neighbours' centres. Value: the box-filtered average
//               of `supersampling`^2 stratified, jittered samples over the pixel's square.
//   Interior    any other pixel whose centre ray hits a surface. Value: the centre sample.
//   Background  any other pixel (centre misses everything). Value: the background colour.
// Supersampling is done where an edge can be: pixels within 2 of a pixel whose centre differs
// from a neighbour's (a straight or gently curved edge crossing a pixel always separates some
// neighbouring centres, so no partially covered pixel of these scenes escapes).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "bench/accuracy_scenes.hpp"
#include "math/camera.hpp"

namespace lambert::bench {

enum class PixelClass : uint8_t { Background, Interior, Edge };

struct ReferenceImage {
    Extent extent;
    std::vector<uint8_t> rgb;       // expected 8-bit value, 3 channels per pixel, row-major
    std::vector<double> linear;     // the same before rounding: clamped to [0, 1], 3 per pixel
    std::vector<PixelClass> cls;    // one per pixel
    std::size_t index(uint32_t x, uint32_t y) const { return std::size_t(y) * extent.width + x; }
};

// `supersampling` >= 4: samples per axis of an edge pixel (so supersampling^2 per pixel). A
// textured-floor scene gets make_floor_reference instead (accuracy_footprint.hpp).
ReferenceImage make_reference(const BenchScene& scene, Extent extent, int supersampling = 8);

}  // namespace lambert::bench
