#include "render/gpu_mesh.hpp"

#include <cstring>
#include <stdexcept>

#include "vk/context.hpp"

namespace lambert {
namespace {

template <typename T>
vk::Buffer upload(const vk::Context& ctx, const std::vector<T>& data, VkBufferUsageFlags usage) {
    vk::Buffer b(ctx, sizeof(T) * data.size(), usage, vk::HostAccess::Write);
    std::memcpy(b.mapped(), data.data(), sizeof(T) * data.size());
    b.flush();
    return b;
}

}  // namespace

GpuMesh::GpuMesh(const vk::Context& ctx, const Mesh& mesh, bool with_normals) {
    if (mesh.positions.empty() || mesh.indices.empty())
        throw std::invalid_argument("mesh '" + mesh.name + "' has no triangles");
    positions_ = upload(ctx, mesh.positions, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT);
    if (with_normals) {
        if (mesh.normals.size() != mesh.positions.size())
            throw std::invalid_argument("mesh '" + mesh.name + "' has no normals for every vertex");
        normals_ = upload(ctx, mesh.normals, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT);
    }
    indices_ = upload(ctx, mesh.indices, VK_BUFFER_USAGE_INDEX_BUFFER_BIT);
    index_count_ = static_cast<uint32_t>(mesh.indices.size());
}

}  // namespace lambert
