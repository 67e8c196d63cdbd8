#include "render/vertex_order.hpp"

#include <meshoptimizer.h>

#include "io/huge_pages.hpp"

namespace lambert {

namespace {

// meshoptimizer's temporaries (the FIFO optimizer's adjacency, several words per index) are
// large, short-lived and written once: on huge pages (io/huge_pages.hpp).
void* meshopt_allocate(std::size_t bytes) {
    void* p = ::operator new(bytes);
    advise_huge_pages(p, bytes);
    return p;
}
void meshopt_deallocate(void* p) { ::operator delete(p); }

}  // namespace

VertexOrder optimize_vertex_order_into(std::span<const uint32_t> indices, std::size_t vertex_count, uint32_t* out) {
    static const bool allocator_set = [] {
        meshopt_setAllocator(meshopt_allocate, meshopt_deallocate);
        return true;
    }();
    (void)allocator_set;
    VertexOrder o;
    meshopt_optimizeVertexCacheFifo(out, indices.data(), indices.size(), vertex_count, kVertexCacheSize);
    resize_huge(o.remap, vertex_count);
    o.vertex_count = meshopt_optimizeVertexFetchRemap(o.remap.data(), out, indices.size(), vertex_count);
    meshopt_remapIndexBuffer(out, out, indices.size(), o.remap.data());
    return o;
}

VertexOrder optimize_vertex_order(std::span<const uint32_t> indices, std::size_t vertex_count) {
    std::vector<uint32_t> out;
    resize_huge(out, indices.size());
    VertexOrder o = optimize_vertex_order_into(indices, vertex_count, out.data());
    o.indices = std::move(out);
    return o;
}

Mesh optimized_copy(const Mesh& mesh) {
    const VertexOrder order = optimize_vertex_order(mesh.indices, mesh.positions.size());
    Mesh out;
    out.name = mesh.name;
    out.indices = order.indices;
    out.positions.resize(order.vertex_count);
    apply_vertex_order<glm::vec3>(order, mesh.positions, out.positions.data());
    if (!mesh.normals.empty()) {
        out.normals.resize(order.vertex_count);
        apply_vertex_order<glm::vec3>(order, mesh.normals, out.normals.data());
    }
    return out;
}

double acmr(std::span<const uint32_t> indices, std::size_t vertex_count, unsigned cache_size) {
    if (indices.empty()) return 0.0;
    const meshopt_VertexCacheStatistics s =
        meshopt_analyzeVertexCache(indices.data(), indices.size(), vertex_count, cache_size, 0, 0);
    return double(s.acmr);
}

}  // namespace lambert
