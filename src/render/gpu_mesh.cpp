#include "render/gpu_mesh.hpp"

#include <cstring>
#include <span>
#include <stdexcept>

#include "render/vertex_order.hpp"
#include "vk/context.hpp"

namespace lambert {
namespace {

// A host-written buffer filled by `fill(destination)` straight in mapped memory (no staging copy).
template <typename T, typename Fill>
vk::Buffer upload(const vk::Context& ctx, std::size_t count, VkBufferUsageFlags usage, Fill fill) {
    vk::Buffer b(ctx, sizeof(T) * count, usage, vk::HostAccess::Write);
    fill(static_cast<T*>(b.mapped()));
    b.flush();
    return b;
}

}  // namespace

GpuMesh::GpuMesh(const vk::Context& ctx, const Mesh& mesh, bool with_normals) {
    if (mesh.positions.empty() || mesh.indices.empty())
        throw std::invalid_argument("mesh '" + mesh.name + "' has no triangles");
    if (with_normals && mesh.normals.size() != mesh.positions.size())
        throw std::invalid_argument("mesh '" + mesh.name + "' has no normals for every vertex");
    if (mesh.indices.size() % 3 != 0)
        throw std::invalid_argument("mesh '" + mesh.name + "' has an index count that is not a multiple of 3");
    for (const uint32_t i : mesh.indices)
        if (i >= mesh.positions.size())
            throw std::invalid_argument("mesh '" + mesh.name + "' has an index past its last vertex");
    // Triangles in vertex-cache order, vertices in first-use order (render/vertex_order.hpp):
    // the same triangles with the same winding, fewer vertex shader runs.
    const VertexOrder order = optimize_vertex_order(mesh.indices, mesh.positions.size());
    const VkBufferUsageFlags vb = VK_BUFFER_USAGE_VERTEX_BUFFER_BIT;
    positions_ = upload<glm::vec3>(ctx, order.vertex_count, vb, [&](glm::vec3* dst) {
        apply_vertex_order<glm::vec3>(order, mesh.positions, dst);
    });
    if (with_normals)
        normals_ = upload<glm::vec3>(ctx, order.vertex_count, vb, [&](glm::vec3* dst) {
            apply_vertex_order<glm::vec3>(order, mesh.normals, dst);
        });
    indices_ = upload<uint32_t>(ctx, order.indices.size(), VK_BUFFER_USAGE_INDEX_BUFFER_BIT, [&](uint32_t* dst) {
        std::memcpy(dst, order.indices.data(), sizeof(uint32_t) * order.indices.size());
    });
    index_count_ = static_cast<uint32_t>(order.indices.size());
}

}  // namespace lambert
