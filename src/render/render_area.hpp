// The render area of a frame: the screen rectangle its visible draws can cover. Renderer::record
// clears and renders only that rectangle (joined with the previous frame's, see KeptContents),
// so lavapipe clears, bins and rasterizes only its tiles; the rest of the target already holds
// the clear values. Conservative by construction: a pixel any draw could cover is inside.
#pragma once

#include <cstdint>
#include <optional>

#include <glm/mat4x4.hpp>
#include <vulkan/vulkan.h>

#include "render/frustum.hpp"

namespace lambert {

// Pixels [x0, x1) x [y0, y1) of an image (Vulkan framebuffer coordinates: x right, y down).
// Empty when x0 >= x1 or y0 >= y1.
struct PixelRect {
    uint32_t x0 = 0, y0 = 0, x1 = 0, y1 = 0;
    bool empty() const { return x0 >= x1 || y0 >= y1; }
    bool operator==(const PixelRect&) const = default;
};

// The whole image.
inline PixelRect full_rect(VkExtent2D e) { return {0, 0, e.width, e.height}; }

// The smallest rectangle holding both (an empty one adds nothing).
PixelRect join(const PixelRect& a, const PixelRect& b);

// The pixels of an image of `extent` (viewport = the whole image) that a triangle with corners
// in `box`, mapped by `clip_from_model`, could cover with any of its samples: the bounding
// rectangle of the box's eight projected corners, widened by 2 pixels (which covers the GPU's
// float arithmetic and the rasterizer's sub-pixel snapping), clipped to the image. Only for a
// box wholly beyond the near plane (beyond_near_plane: every corner has w > 0, and the
// projection of the box is the convex hull of its projected corners); nullopt otherwise, and for
// NaNs or an empty box: the draw could cover any pixel.
std::optional<PixelRect> covered_rect(const MeshBox& box, const glm::dmat4& clip_from_model, VkExtent2D extent);

// What a target's images hold between frames, for Renderer::record (Attachments::kept). A
// target passes one when its images keep their contents from frame to frame (their layout
// transitions do not discard them). After a record(), every pixel of the stored images (the
// colour or its resolve, and a kept depth or normal image or their resolves) outside `drawn`
// holds that frame's clear values; the next record() then clears and renders only the join of
// its own covered rectangle and `drawn`. The contract holds only if every recorded frame is
// submitted, in the order recorded: a target whose command buffer was recorded but not run must
// set `known` to false.
struct KeptContents {
    bool known = false;  // false: the images may hold anything (before the first frame)
    VkExtent2D extent{};
    PixelRect drawn;
    float color[4] = {0, 0, 0, 0};  // the clear values of that frame
    float depth = 0.0f;
};

}  // namespace lambert
