// Vertex-cache and vertex-fetch ordering of indexed meshes (meshoptimizer), applied at upload.
// The triangle set and every triangle's winding are kept; only the order of triangles, the
// rotation of each triangle's three indices and the order of vertices change.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "scene/scene.hpp"

namespace lambert {

struct VertexOrder {
    std::vector<uint32_t> indices;  // into the reordered vertices
    std::vector<uint32_t> remap;    // old vertex -> new vertex (~0u: unused, dropped)
    std::size_t vertex_count = 0;   // vertices after reordering (unused ones dropped)
};

// The FIFO cache size the order is made for. On lavapipe (bench perf, interleaved frames) the
// FIFO optimizer at 32 entries drew as fast as meshopt_optimizeVertexCache's LRU order (1M-tri
// sphere: -4..6 %, 1M-tri glb: -20..25 % against the file's order) at a tenth of its upload cost
// (+20 ms instead of +210 ms for 1M triangles), which matters for one-shot renders.
inline constexpr unsigned kVertexCacheSize = 32;

// Triangles reordered for a FIFO post-transform vertex cache (meshopt_optimizeVertexCacheFifo),
// then vertices renumbered in first-use order (meshopt_optimizeVertexFetchRemap).
// `indices.size()` must be a multiple of 3 and every index < vertex_count.
VertexOrder optimize_vertex_order(std::span<const uint32_t> indices, std::size_t vertex_count);
// The same, with the reordered indices written to `out` (indices.size() of them) instead of
// VertexOrder::indices, which stays empty.
VertexOrder optimize_vertex_order_into(std::span<const uint32_t> indices, std::size_t vertex_count, uint32_t* out);

// Writes `src` reordered by `order.remap` into `dst` (order.vertex_count elements).
template <typename T>
void apply_vertex_order(const VertexOrder& order, std::span<const T> src, T* dst) {
    for (std::size_t i = 0; i < src.size(); ++i)
        if (order.remap[i] != ~0u) dst[order.remap[i]] = src[i];
}

// The mesh with optimize_vertex_order applied to its indices and every vertex stream.
Mesh optimized_copy(const Mesh& mesh);

// Average cache miss ratio (vertex shader invocations per triangle) of `indices` for a FIFO
// post-transform cache of `cache_size` entries (meshopt_analyzeVertexCache). 3.0 is the worst.
double acmr(std::span<const uint32_t> indices, std::size_t vertex_count, unsigned cache_size = kVertexCacheSize);

}  // namespace lambert
