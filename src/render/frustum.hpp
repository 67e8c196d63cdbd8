// Per-object frustum culling for Renderer::record. Conservative by construction: a draw is
// skipped only when its mesh's model-space bounding box lies, with a margin, entirely on the
// outside of one clip plane, so nothing that could cover a pixel is ever culled.
#pragma once

#include <span>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

namespace lambert {

// Axis-aligned box in model space. An empty box (no points) has lo > hi and is never culled.
struct MeshBox {
    glm::dvec3 lo{1.0};
    glm::dvec3 hi{-1.0};
};

// The box around every position (all of them, indexed or not: a superset is still conservative).
MeshBox mesh_box(std::span<const glm::vec3> positions);

// True when every point of `box` mapped by `clip_from_model` (homogeneous, Vulkan clip space:
// visible iff -w <= x <= w, -w <= y <= w, 0 <= z <= w) is outside the same plane by more than a
// relative margin of 1e-5 that covers the GPU's float arithmetic. The test is linear in
// homogeneous coordinates, so it is exact for points behind the eye too. NaNs and empty boxes
// give false (drawn). With reverse-Z (math/camera.hpp) z <= w is the near plane and 0 <= z the
// far one; with an infinite far plane clip z is n * w_model > 0 for every point, so nothing is
// ever outside the far plane and only the other five cull.
bool outside_frustum(const MeshBox& box, const glm::dmat4& clip_from_model);

// True when every point of `box` is beyond the near plane (reverse-Z: clip w - z > 0) by the
// same relative margin: the near plane then clips none of it, and the eye is outside it (the
// eye's clip w - z is -n f / (f - n) < 0, or -n with an infinite far plane, and w - z is affine
// over the box, so positive at its corners means positive everywhere in it). With a closed mesh
// inside the box this is what lets the renderer cull back faces of a double-sided draw
// (scene/mesh_shape.hpp). NaNs and empty boxes give false.
bool beyond_near_plane(const MeshBox& box, const glm::dmat4& clip_from_model);

}  // namespace lambert
