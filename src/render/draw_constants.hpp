// The per-draw push constants and the lecture's toShader().
#pragma once

#include <cstdint>

#include <vulkan/vulkan.h>

#include "math/camera.hpp"
#include "render/gpu_interface.hpp"
#include "render/shader_features.hpp"
#include "scene/draw_list.hpp"

namespace lambert {

// Everything in double until the last step: the model matrix is made camera-relative
// (T(-eye) * M) so large translations cancel before the conversion to float. The normal matrix
// is the one info(features.variant).normal_source names (lambert's, unless a comparison variant
// asks). With a materials buffer the colour slot holds `material_index`; without one it holds
// the draw's one colour (diffuse, or ambient when the diffuse term is off).
DrawConstants make_draw_constants(const PreparedDraw& draw, const Camera& camera, const ShaderFeatures& features,
                                  uint32_t material_index = 0);

// The lecture's ModelStack::toShader(): pushes the model matrix and the colour or material
// index, and the normal matrix only when the variant declares it (the Vulkan form of the
// optional setNormalLoc()). `layout` must have one VERTEX|FRAGMENT range of
// push_constant_bytes(features).
void to_shader(VkCommandBuffer cmd, VkPipelineLayout layout, const ShaderFeatures& features, const DrawConstants& constants);

}  // namespace lambert
