// Vertex-cache ordering at upload (render/vertex_order.hpp): the optimized mesh has exactly the
// same triangles (by vertex position and normal), each with the same winding, and a better
// average cache miss ratio.
#include <algorithm>
#include <array>
#include <random>
#include <tuple>
#include <vector>

#include <gtest/gtest.h>

#include "render/mesh_layout.hpp"
#include "render/vertex_order.hpp"
#include "scene/procedural.hpp"

namespace lambert {
namespace {

using Corner = std::array<float, 6>;        // position and normal
using Triangle = std::array<Corner, 3>;

Corner corner(const Mesh& m, uint32_t i) {
    const glm::vec3 p = m.positions[i];
    const glm::vec3 n = m.normals.empty() ? glm::vec3(0.0f) : m.normals[i];
    return {p.x, p.y, p.z, n.x, n.y, n.z};
}

// Every triangle rotated so its smallest corner comes first: rotation keeps the winding, so two
// meshes have the same sorted list iff they have the same triangles with the same windings.
std::vector<Triangle> canonical_triangles(const Mesh& m) {
    std::vector<Triangle> out;
    for (std::size_t t = 0; t + 2 < m.indices.size(); t += 3) {
        Triangle tri = {corner(m, m.indices[t]), corner(m, m.indices[t + 1]), corner(m, m.indices[t + 2])};
        const auto first = std::min_element(tri.begin(), tri.end()) - tri.begin();
        std::rotate(tri.begin(), tri.begin() + first, tri.end());
        out.push_back(tri);
    }
    std::sort(out.begin(), out.end());
    return out;
}

Mesh shuffled(Mesh m) {
    std::vector<std::array<uint32_t, 3>> tris;
    for (std::size_t t = 0; t < m.indices.size(); t += 3) tris.push_back({m.indices[t], m.indices[t + 1], m.indices[t + 2]});
    std::mt19937 rng(42);
    std::shuffle(tris.begin(), tris.end(), rng);
    m.indices.clear();
    for (const auto& t : tris) m.indices.insert(m.indices.end(), t.begin(), t.end());
    return m;
}

void expect_same_triangles_better_cache(const Mesh& before) {
    const Mesh after = optimized_copy(before);
    ASSERT_EQ(after.indices.size(), before.indices.size());
    EXPECT_LE(after.positions.size(), before.positions.size());
    EXPECT_EQ(after.normals.size(), after.positions.size());
    EXPECT_TRUE(canonical_triangles(after) == canonical_triangles(before)) << "triangles or windings changed";
    const double a = acmr(after.indices, after.positions.size());
    const double b = acmr(before.indices, before.positions.size());
    EXPECT_LT(a, b) << "ACMR before " << b << ", after " << a;
    ::testing::Test::RecordProperty("acmr_before", std::to_string(b));
    ::testing::Test::RecordProperty("acmr_after", std::to_string(a));
}

TEST(VertexOrderTest, GridOrderedSphere) { expect_same_triangles_better_cache(make_sphere(256, 128)); }

TEST(VertexOrderTest, ShuffledTorus) { expect_same_triangles_better_cache(shuffled(make_torus(2.0, 0.5, 96, 48))); }

TEST(VertexOrderTest, UnusedVerticesAreDroppedAndIndicesStayInRange) {
    Mesh m = make_cube();
    m.positions.emplace_back(9.0f, 9.0f, 9.0f);  // referenced by no triangle
    m.normals.emplace_back(0.0f, 0.0f, 1.0f);
    const VertexOrder o = optimize_vertex_order(m.indices, m.positions.size());
    EXPECT_EQ(o.vertex_count, m.positions.size() - 1);
    EXPECT_EQ(o.remap.back(), ~0u);
    for (const uint32_t i : o.indices) EXPECT_LT(i, o.vertex_count);
    const Mesh after = optimized_copy(m);
    EXPECT_TRUE(canonical_triangles(after) == canonical_triangles(m));
}

// The two-thread layout of GpuMeshes writes the bytes of the one-thread loop: one large mesh (the
// path that touches pages ahead), several meshes (orders split between the threads), unused
// vertices, colours and texture coordinates on some meshes only, no normals, and indices ordered
// off to the side.
struct Streams {
    std::vector<glm::vec3> positions, normals, colors;
    std::vector<glm::vec2> uvs;
    std::vector<uint32_t> indices;
    MeshStreams view(bool normals_on, bool colors_on, bool readable) {
        return {positions.data(), normals_on ? normals.data() : nullptr, colors_on ? colors.data() : nullptr,
                colors_on ? uvs.data() : nullptr, indices.data(), readable};
    }
};

Streams sized(std::span<const Mesh> meshes) {
    std::size_t v = 0, i = 0;
    for (const Mesh& m : meshes) {
        v += m.positions.size();
        i += m.indices.size();
    }
    Streams s;
    s.positions.assign(v, glm::vec3(-7.0f));
    s.normals.assign(v, glm::vec3(-7.0f));
    s.colors.assign(v, glm::vec3(-7.0f));
    s.uvs.assign(v, glm::vec2(-7.0f));
    s.indices.assign(i, 0xDEADBEEFu);
    return s;
}

void expect_same_layout(std::span<const Mesh> meshes, bool normals_on, bool colors_on, bool readable) {
    Streams a = sized(meshes), b = sized(meshes);
    const std::vector<MeshRange> ra = write_mesh_streams(meshes, a.view(normals_on, colors_on, readable));
    const std::vector<MeshRange> rb = write_mesh_streams_serial(meshes, b.view(normals_on, colors_on, true));
    ASSERT_EQ(ra.size(), rb.size());
    for (std::size_t i = 0; i < ra.size(); ++i) {
        EXPECT_EQ(ra[i].first_index, rb[i].first_index) << i;
        EXPECT_EQ(ra[i].index_count, rb[i].index_count) << i;
        EXPECT_EQ(ra[i].vertex_offset, rb[i].vertex_offset) << i;
        EXPECT_EQ(ra[i].vertex_count, rb[i].vertex_count) << i;
    }
    EXPECT_TRUE(a.indices == b.indices);
    EXPECT_TRUE(a.positions == b.positions);
    EXPECT_TRUE(a.normals == b.normals);
    EXPECT_TRUE(a.colors == b.colors);
    EXPECT_TRUE(a.uvs == b.uvs);
}

TEST(VertexOrderTest, TwoThreadLayoutEqualsTheSerialLoop) {
    const std::vector<Mesh> one = {make_sphere(400, 200)};
    expect_same_layout(one, true, false, true);
    expect_same_layout(one, false, true, false);
    Mesh cube = make_cube();
    cube.positions.emplace_back(9.0f, 9.0f, 9.0f);  // unused: dropped
    cube.normals.emplace_back(0.0f, 0.0f, 1.0f);
    Mesh coloured = make_torus(2.0, 0.5, 40, 20);
    for (std::size_t i = 0; i < coloured.positions.size(); ++i) {  // and texture coordinates
        coloured.colors.emplace_back(float(i % 7) / 7.0f, 0.5f, 1.0f);
        coloured.uvs.emplace_back(float(i % 5) / 5.0f, float(i % 3) / 3.0f);
    }
    // Above the size where the second thread is used (131,072 triangles).
    const std::vector<Mesh> several = {make_sphere(400, 200), cube, shuffled(make_torus(2.0, 0.5, 192, 96)), coloured,
                                       make_cylinder(30)};
    expect_same_layout(several, true, true, true);
    expect_same_layout(several, true, false, false);
    expect_same_layout(several, false, false, true);
}

}  // namespace
}  // namespace lambert
