// How GpuMeshes lays a scene's meshes out in its shared streams: per mesh, the triangles in
// vertex-cache order and the vertices in first-use order (render/vertex_order.hpp), the meshes one
// after the other. write_mesh_streams does it on two threads — the meshes' orders split between
// them, the vertex streams split between them (positions on one, normals and colours on the
// other: the first write to each fresh page is the costly part, io/huge_pages.hpp), a single
// mesh's indices ordered straight into the index buffer — and writes exactly what the one-thread
// loop writes (write_mesh_streams_serial, kept for test_vertex_order to compare against).
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "scene/scene.hpp"

namespace lambert {

// Where one mesh lies in the shared buffers: vkCmdDrawIndexed(index_count, 1, first_index,
// vertex_offset, 0) draws it.
struct MeshRange {
    uint32_t first_index = 0;
    uint32_t index_count = 0;
    int32_t vertex_offset = 0;
    uint32_t vertex_count = 0;  // the vertices its indices use, from vertex_offset on (not a draw parameter)
};

// Destinations with room for every mesh's vertices and indices (the sums of positions.size() and
// indices.size()). normals, colors and uvs may be null (the stream is not written). A mesh without
// colours gets white ones, one without texture coordinates (0, 0).
struct MeshStreams {
    glm::vec3* positions = nullptr;
    glm::vec3* normals = nullptr;
    glm::vec3* colors = nullptr;
    glm::vec2* uvs = nullptr;
    uint32_t* indices = nullptr;
    // False for memory that is slow to read back (a GPU's write-combined mapping): the orders are
    // then made in ordinary memory and copied, since ordering reads the indices it wrote.
    bool indices_readable = true;
};

// Meshes must have triangles, in-range indices, a normal per vertex when normals are written and
// colours and texture coordinates empty or one per vertex (GpuMeshes checks).
std::vector<MeshRange> write_mesh_streams(std::span<const Mesh> meshes, const MeshStreams& out);
std::vector<MeshRange> write_mesh_streams_serial(std::span<const Mesh> meshes, const MeshStreams& out);
// write_mesh_streams, emptying each mesh's streams (their storage freed) as soon as `out` holds
// them: its indices once ordered, each vertex stream once written. The same bytes are written; the
// meshes keep their names. A one-shot render thus holds one copy of a stream where it held two.
std::vector<MeshRange> move_mesh_streams(std::span<Mesh> meshes, const MeshStreams& out);

}  // namespace lambert
