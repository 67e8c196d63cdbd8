#include "render/mesh_layout.hpp"

#include <algorithm>
#include <cstring>

#include "io/optional_thread.hpp"
#include "render/vertex_order.hpp"

namespace lambert {
namespace {

constexpr std::size_t kTwoThreadIndices = std::size_t(3) << 17;  // 393,216 indices: 131,072 triangles

// Frees a stream's storage (clear() would keep it).
template <typename T>
void release(std::vector<T>& v) {
    std::vector<T>().swap(v);
}

struct Ordered {
    std::vector<uint32_t> remap;  // old vertex -> new (~0u: unused)
    std::size_t vertex_count = 0;
};

// The mesh's vertex-cache order, its indices written to `indices`.
Ordered order_into(const Mesh& m, uint32_t* indices, bool readable) {
    if (!readable) {
        const VertexOrder o = optimize_vertex_order(m.indices, m.positions.size());
        std::memcpy(indices, o.indices.data(), sizeof(uint32_t) * o.indices.size());
        return {o.remap, o.vertex_count};
    }
    VertexOrder o = optimize_vertex_order_into(m.indices, m.positions.size(), indices);
    return {std::move(o.remap), o.vertex_count};
}

void write_vertices(const Mesh& m, const Ordered& o, std::size_t at, const MeshStreams& out, int stream) {
    const auto apply = [&](const auto& src, auto* dst) {
        for (std::size_t i = 0; i < src.size(); ++i)
            if (o.remap[i] != ~0u) dst[o.remap[i]] = src[i];
    };
    if (stream == 0) apply(m.positions, out.positions + at);
    if (stream == 1 && out.normals) apply(m.normals, out.normals + at);
    if (stream == 2 && out.colors) {
        if (m.colors.empty()) std::fill_n(out.colors + at, o.vertex_count, glm::vec3(1.0f));
        else apply(m.colors, out.colors + at);
    }
    if (stream == 3 && out.uvs) {
        if (m.uvs.empty()) std::fill_n(out.uvs + at, o.vertex_count, glm::vec2(0.0f));
        else apply(m.uvs, out.uvs + at);
    }
}

// The one-thread loop; with `owned` (the meshes themselves, writable), each stream is freed once
// written.
std::vector<MeshRange> serial_streams(std::span<const Mesh> meshes, const MeshStreams& out, Mesh* owned) {
    std::vector<MeshRange> ranges;
    ranges.reserve(meshes.size());
    uint32_t vertex_at = 0, index_at = 0;
    for (std::size_t i = 0; i < meshes.size(); ++i) {
        const Mesh& m = meshes[i];
        const VertexOrder order = optimize_vertex_order(m.indices, m.positions.size());
        if (owned) release(owned[i].indices);
        apply_vertex_order<glm::vec3>(order, m.positions, out.positions + vertex_at);
        if (owned) release(owned[i].positions);
        if (out.normals) apply_vertex_order<glm::vec3>(order, m.normals, out.normals + vertex_at);
        if (owned) release(owned[i].normals);
        if (out.colors && !m.colors.empty()) apply_vertex_order<glm::vec3>(order, m.colors, out.colors + vertex_at);
        if (out.colors && m.colors.empty()) std::fill_n(out.colors + vertex_at, order.vertex_count, glm::vec3(1.0f));
        if (owned) release(owned[i].colors);
        if (out.uvs && !m.uvs.empty()) apply_vertex_order<glm::vec2>(order, m.uvs, out.uvs + vertex_at);
        if (out.uvs && m.uvs.empty()) std::fill_n(out.uvs + vertex_at, order.vertex_count, glm::vec2(0.0f));
        if (owned) release(owned[i].uvs);
        std::memcpy(out.indices + index_at, order.indices.data(), sizeof(uint32_t) * order.indices.size());
        ranges.push_back({index_at, static_cast<uint32_t>(order.indices.size()), static_cast<int32_t>(vertex_at),
                          static_cast<uint32_t>(order.vertex_count)});
        vertex_at += static_cast<uint32_t>(order.vertex_count);
        index_at += static_cast<uint32_t>(order.indices.size());
    }
    return ranges;
}

std::vector<MeshRange> streams(std::span<const Mesh> meshes, const MeshStreams& out, Mesh* owned) {
    const std::size_t n = meshes.size();
    // Indices: a mesh's lie at the sum of the index counts before it, and they are relative to its
    // vertex offset, so every mesh can be ordered at once. Vertices: their offsets need the
    // vertex counts after ordering (unused vertices are dropped), so they are written afterwards.
    std::vector<std::size_t> first_index(n + 1, 0);
    for (std::size_t i = 0; i < n; ++i) first_index[i + 1] = first_index[i] + meshes[i].indices.size();
    // Below some 100k triangles a second thread costs more than it saves (its start, and on a
    // busy machine the wait for a core).
    if (first_index[n] < kTwoThreadIndices) return serial_streams(meshes, out, owned);
    std::vector<Ordered> ordered(n);
    // The meshes split by index count, each thread taking the next mesh from its end.
    std::size_t split = 0;
    for (std::size_t half = first_index[n] / 2; split < n && first_index[split + 1] <= half;) ++split;
    if (n == 1) split = 1;
    const auto order_range = [&](std::size_t from, std::size_t to) {
        for (std::size_t i = from; i < to; ++i) {
            ordered[i] = order_into(meshes[i], out.indices + first_index[i], out.indices_readable);
            if (owned) release(owned[i].indices);  // only this thread reads mesh i's indices
        }
    };
    // One mesh is ordered on this thread alone: its vertex pages are not touched meanwhile, which
    // would add them to the peak memory of meshoptimizer's temporaries (and the faults are
    // taken on both threads below anyway).
    if (n == 1) order_range(0, 1);
    else run_both([&] { order_range(0, split); }, [&] { order_range(split, n); });
    std::vector<MeshRange> ranges(n);
    std::vector<std::size_t> vertex_at(n, 0);
    for (std::size_t i = 0, at = 0; i < n; at += ordered[i].vertex_count, ++i) {
        vertex_at[i] = at;
        ranges[i] = {static_cast<uint32_t>(first_index[i]), static_cast<uint32_t>(first_index[i + 1] - first_index[i]),
                     static_cast<int32_t>(at), static_cast<uint32_t>(ordered[i].vertex_count)};
    }
    // Vertex streams: positions on this thread, normals, colours and texture coordinates on the
    // other (each thread frees only the streams it reads).
    run_both([&] {
                 for (std::size_t i = 0; i < n; ++i) {
                     write_vertices(meshes[i], ordered[i], vertex_at[i], out, 0);
                     if (owned) release(owned[i].positions);
                 }
             },
             [&] {
                 for (std::size_t i = 0; i < n; ++i) {
                     write_vertices(meshes[i], ordered[i], vertex_at[i], out, 1);
                     write_vertices(meshes[i], ordered[i], vertex_at[i], out, 2);
                     write_vertices(meshes[i], ordered[i], vertex_at[i], out, 3);
                     if (owned) {
                         release(owned[i].normals);
                         release(owned[i].colors);
                         release(owned[i].uvs);
                     }
                 }
             });
    return ranges;
}

}  // namespace

std::vector<MeshRange> write_mesh_streams_serial(std::span<const Mesh> meshes, const MeshStreams& out) {
    return serial_streams(meshes, out, nullptr);
}

std::vector<MeshRange> write_mesh_streams(std::span<const Mesh> meshes, const MeshStreams& out) {
    return streams(meshes, out, nullptr);
}

std::vector<MeshRange> move_mesh_streams(std::span<Mesh> meshes, const MeshStreams& out) {
    return streams(meshes, out, meshes.data());
}

}  // namespace lambert
