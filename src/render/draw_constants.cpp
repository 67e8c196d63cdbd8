#include "render/draw_constants.hpp"

#include <glm/gtc/matrix_inverse.hpp>

namespace lambert {

DrawConstants make_draw_constants(const PreparedDraw& draw, const Camera& camera, Variant variant) {
    DrawConstants c{};
    c.model = glm::mat4(camera_relative(camera, draw.draw.model));
    c.color = glm::vec4(glm::vec3(draw.draw.material.diffuse), 1.0f);
    if (info(variant).normal_source == NormalMatrixSource::FloatInverseTranspose) {
        // Method (b): the float 3x3 the GPU receives, inverted and transposed in float.
        const glm::mat3 n = glm::inverseTranspose(glm::mat3(c.model));
        for (int i = 0; i < 3; ++i) c.normal_matrix[i] = glm::vec4(n[i], 0.0f);
    } else {
        for (int i = 0; i < 3; ++i) c.normal_matrix[i] = glm::vec4(glm::vec3(draw.normal.matrix[i]), 0.0f);
    }
    return c;
}

void to_shader(VkCommandBuffer cmd, VkPipelineLayout layout, Variant variant, const DrawConstants& constants) {
    vkCmdPushConstants(cmd, layout, VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0,
                       info(variant).push_constant_bytes, &constants);
}

}  // namespace lambert
