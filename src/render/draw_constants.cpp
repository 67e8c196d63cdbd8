#include "render/draw_constants.hpp"

#include <cstring>

#include <glm/gtc/matrix_inverse.hpp>

namespace lambert {

DrawConstants make_draw_constants(const PreparedDraw& draw, const Camera& camera, const ShaderFeatures& features,
                                  uint32_t material_index) {
    DrawConstants c{};
    c.model = glm::mat4(camera_relative(camera, draw.draw.model));
    if (features.material_buffer) {
        std::memcpy(&c.color, &material_index, sizeof material_index);
    } else {
        const Material& m = draw.draw.material;
        c.color = glm::vec4(glm::vec3(features.diffuse ? m.diffuse : m.ambient), 1.0f);
    }
    const VariantInfo& vi = info(features.variant);
    if (!vi.normal_matrix) return c;
    if (vi.normal_source == NormalMatrixSource::FloatInverseTranspose) {
        // Method (b): the float 3x3 the GPU receives, inverted and transposed in float.
        const glm::mat3 n = glm::inverseTranspose(glm::mat3(c.model));
        for (int i = 0; i < 3; ++i) c.normal_matrix[i] = glm::vec4(n[i], 0.0f);
    } else {
        for (int i = 0; i < 3; ++i) c.normal_matrix[i] = glm::vec4(glm::vec3(draw.normal.matrix[i]), 0.0f);
    }
    return c;
}

void to_shader(VkCommandBuffer cmd, VkPipelineLayout layout, const ShaderFeatures& features, const DrawConstants& constants) {
    vkCmdPushConstants(cmd, layout, VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0,
                       push_constant_bytes(features), &constants);
}

}  // namespace lambert
