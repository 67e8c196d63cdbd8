#include "render/gpu_mesh.hpp"

#include <algorithm>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <string>

#include "io/huge_pages.hpp"
#include "render/vertex_order.hpp"
#include "vk/context.hpp"

namespace lambert {
namespace {

void check_mesh(const Mesh& mesh, bool with_normals) {
    if (mesh.positions.empty() || mesh.indices.empty())
        throw std::invalid_argument("mesh '" + mesh.name + "' has no triangles");
    if (with_normals && mesh.normals.size() != mesh.positions.size())
        throw std::invalid_argument("mesh '" + mesh.name + "' has no normals for every vertex");
    if (!mesh.colors.empty() && mesh.colors.size() != mesh.positions.size())
        throw std::invalid_argument("mesh '" + mesh.name + "' has vertex colours, but not one per vertex");
    if (!mesh.uvs.empty() && mesh.uvs.size() != mesh.positions.size())
        throw std::invalid_argument("mesh '" + mesh.name + "' has texture coordinates, but not one per vertex");
    if (mesh.indices.size() % 3 != 0)
        throw std::invalid_argument("mesh '" + mesh.name + "' has an index count that is not a multiple of 3");
    for (const uint32_t i : mesh.indices)
        if (i >= mesh.positions.size())
            throw std::invalid_argument("mesh '" + mesh.name + "' has an index past its last vertex");
}

}  // namespace

GpuMeshes::GpuMeshes(const vk::Context& ctx, std::span<const Mesh> meshes, bool with_normals, bool with_colors,
                     bool with_uvs)
    : GpuMeshes(ctx, meshes, nullptr, with_normals, with_colors, with_uvs) {}

GpuMeshes GpuMeshes::taking(const vk::Context& ctx, std::span<Mesh> meshes, bool with_normals, bool with_colors,
                            bool with_uvs) {
    return GpuMeshes(ctx, meshes, meshes.data(), with_normals, with_colors, with_uvs);
}

GpuMeshes::GpuMeshes(const vk::Context& ctx, std::span<const Mesh> meshes, Mesh* owned, bool with_normals,
                     bool with_colors, bool with_uvs) {
    uint64_t vertices = 0, indices = 0;
    for (const Mesh& m : meshes) {
        check_mesh(m, with_normals);
        vertices += m.positions.size();  // an upper bound: unused vertices are dropped below
        indices += m.indices.size();
    }
    if (vertices > uint64_t{std::numeric_limits<int32_t>::max()} || indices > uint64_t{std::numeric_limits<uint32_t>::max()})
        throw std::invalid_argument("the scene has " + std::to_string(vertices) + " vertices and " +
                                    std::to_string(indices) + " indices; one draw list holds at most 2^31 - 1 and 2^32 - 1");
    if (meshes.empty()) return;
    const VkBufferUsageFlags vb = VK_BUFFER_USAGE_VERTEX_BUFFER_BIT;
    positions_ = vk::Buffer(ctx, sizeof(glm::vec3) * vertices, vb, vk::HostAccess::Write);
    if (with_normals) normals_ = vk::Buffer(ctx, sizeof(glm::vec3) * vertices, vb, vk::HostAccess::Write);
    if (with_colors) colors_ = vk::Buffer(ctx, sizeof(glm::vec3) * vertices, vb, vk::HostAccess::Write);
    if (with_uvs) uvs_ = vk::Buffer(ctx, sizeof(glm::vec2) * vertices, vb, vk::HostAccess::Write);
    indices_ = vk::Buffer(ctx, sizeof(uint32_t) * indices, VK_BUFFER_USAGE_INDEX_BUFFER_BIT, vk::HostAccess::Write);

    // Written once, front to back: on huge pages where the mapping allows (io/huge_pages.hpp).
    advise_huge_pages(positions_.mapped(), sizeof(glm::vec3) * vertices);
    if (with_normals) advise_huge_pages(normals_.mapped(), sizeof(glm::vec3) * vertices);
    if (with_colors) advise_huge_pages(colors_.mapped(), sizeof(glm::vec3) * vertices);
    if (with_uvs) advise_huge_pages(uvs_.mapped(), sizeof(glm::vec2) * vertices);
    advise_huge_pages(indices_.mapped(), sizeof(uint32_t) * indices);
    MeshStreams out;
    out.positions = static_cast<glm::vec3*>(positions_.mapped());
    out.normals = with_normals ? static_cast<glm::vec3*>(normals_.mapped()) : nullptr;
    out.colors = with_colors ? static_cast<glm::vec3*>(colors_.mapped()) : nullptr;
    out.uvs = with_uvs ? static_cast<glm::vec2*>(uvs_.mapped()) : nullptr;
    out.indices = static_cast<uint32_t*>(indices_.mapped());
    out.indices_readable = indices_.host_cached();
    // Triangles in vertex-cache order, vertices in first-use order (render/mesh_layout.hpp): the
    // same triangles with the same winding, fewer vertex shader runs.
    ranges_ = owned ? move_mesh_streams(std::span<Mesh>(owned, meshes.size()), out) : write_mesh_streams(meshes, out);
    positions_.flush();
    if (with_normals) normals_.flush();
    if (with_colors) colors_.flush();
    if (with_uvs) uvs_.flush();
    indices_.flush();
}

Mesh GpuMeshes::read_back(std::size_t mesh) const {
    const MeshRange& r = ranges_.at(mesh);
    positions_.invalidate();
    indices_.invalidate();
    Mesh m;
    const auto* p = static_cast<const glm::vec3*>(positions_.mapped()) + r.vertex_offset;
    m.positions.assign(p, p + r.vertex_count);
    const auto* i = static_cast<const uint32_t*>(indices_.mapped()) + r.first_index;
    m.indices.assign(i, i + r.index_count);
    return m;
}

}  // namespace lambert
