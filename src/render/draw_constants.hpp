// The per-draw push constants and the lecture's toShader().
#pragma once

#include <vulkan/vulkan.h>

#include "math/camera.hpp"
#include "render/gpu_interface.hpp"
#include "render/variant.hpp"
#include "scene/draw_list.hpp"

namespace lambert {

// Everything in double until the last step: the model matrix is made camera-relative
// (T(-eye) * M) so large translations cancel before the conversion to float. The normal matrix
// is the one info(variant).normal_source names (lambert's, unless a comparison variant asks).
DrawConstants make_draw_constants(const PreparedDraw& draw, const Camera& camera, Variant variant = Variant::Full);

// The lecture's ModelStack::toShader(): pushes the model matrix and colour, and the normal
// matrix only when the variant declares it (the Vulkan form of the optional setNormalLoc()).
// `layout` must have been made with one VERTEX|FRAGMENT range of info(variant).push_constant_bytes.
void to_shader(VkCommandBuffer cmd, VkPipelineLayout layout, Variant variant, const DrawConstants& constants);

}  // namespace lambert
