// GpuMeshes: every Mesh of a scene in shared GPU buffers (positions, normals, vertex colours,
// texture coordinates, uint32 indices), each mesh a range of them. A few allocations however many meshes a scene has: a
// model of 65,000 small objects costs its data, not 195,000 buffers of a page or more each.
// Only the streams the pipeline reads are uploaded.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "render/mesh_layout.hpp"
#include "scene/scene.hpp"
#include "vk/memory.hpp"

namespace lambert {

namespace vk { class Context; }

class GpuMeshes {
public:
    // Throws std::invalid_argument when a mesh has no triangles, a bad index, or (with
    // `with_normals`) no normal per vertex, and when the scene has more than 2^31 - 1 vertices
    // or 2^32 - 1 indices in all. With `with_colors`, a mesh without vertex colours gets white
    // ones (a colour stream is read for every draw of the pipeline); with `with_uvs`, a mesh
    // without texture coordinates gets (0, 0) (its draws read the white texture).
    GpuMeshes(const vk::Context& ctx, std::span<const Mesh> meshes, bool with_normals, bool with_colors = false,
              bool with_uvs = false);
    // The same upload, emptying each mesh's streams as the buffers take them (move_mesh_streams,
    // render/mesh_layout.hpp): the meshes keep their names and nothing else. A mesh the checks
    // refuse throws before anything is moved.
    static GpuMeshes taking(const vk::Context& ctx, std::span<Mesh> meshes, bool with_normals, bool with_colors,
                            bool with_uvs);

    // Mesh `mesh` as uploaded, read back from the buffers: its positions and indices in
    // vertex-cache order (the same triangles, each with its corners in the same order, as
    // render/vertex_order.hpp keeps them; unused vertices dropped), no other stream. For the CPU
    // checks that run after a mesh was taken (app/feedback.hpp's empty-frame causes).
    Mesh read_back(std::size_t mesh) const;

    VkBuffer positions() const { return positions_.handle(); }
    VkBuffer normals() const { return normals_.handle(); }  // VK_NULL_HANDLE when not uploaded
    VkBuffer colors() const { return colors_.handle(); }    // VK_NULL_HANDLE when not uploaded
    VkBuffer uvs() const { return uvs_.handle(); }          // VK_NULL_HANDLE when not uploaded
    VkBuffer indices() const { return indices_.handle(); }
    const MeshRange& range(std::size_t mesh) const { return ranges_[mesh]; }

private:
    GpuMeshes(const vk::Context& ctx, std::span<const Mesh> meshes, Mesh* owned, bool with_normals, bool with_colors,
              bool with_uvs);

    vk::Buffer positions_;
    vk::Buffer normals_;
    vk::Buffer colors_;
    vk::Buffer uvs_;
    vk::Buffer indices_;
    std::vector<MeshRange> ranges_;
};

}  // namespace lambert
