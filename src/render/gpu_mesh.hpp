// GpuMesh: one Mesh in GPU buffers, one stream per attribute, uint32 indices. Only the streams
// the variant reads are uploaded.
#pragma once

#include <cstdint>

#include "scene/scene.hpp"
#include "vk/memory.hpp"

namespace lambert {

namespace vk { class Context; }

class GpuMesh {
public:
    // Throws std::invalid_argument when `with_normals` and the mesh has no normals.
    GpuMesh(const vk::Context& ctx, const Mesh& mesh, bool with_normals);

    VkBuffer positions() const { return positions_.handle(); }
    VkBuffer normals() const { return normals_.handle(); }  // VK_NULL_HANDLE when not uploaded
    VkBuffer indices() const { return indices_.handle(); }
    uint32_t index_count() const { return index_count_; }

private:
    vk::Buffer positions_;
    vk::Buffer normals_;
    vk::Buffer indices_;
    uint32_t index_count_ = 0;
};

}  // namespace lambert
