// Helpers shared by the model-import tests (test_import_gltf, test_import_obj, test_import_bad):
// loading through import_model, triangle soups in world space and their fingerprints, a
// well-formedness check, scratch directories.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <glm/geometric.hpp>

#include "scene/mesh_tools.hpp"
#include "scene/model_import.hpp"

namespace lambert::test {

namespace fs = std::filesystem;

inline fs::path model_path(const std::string& rel) { return fs::path(LAMBERT_SOURCE_DIR) / "assets/models" / rel; }
inline fs::path bad_dir() { return fs::path(LAMBERT_SOURCE_DIR) / "tests/data/bad"; }

// `color`, when set, overrides the file's materials with Material::colored(color).
inline Scene load(const fs::path& p, std::optional<glm::dvec3> color = {}, ImportOptions options = {}) {
    Scene s;
    ModelStack stack;
    import_model(p, stack, s, color ? std::optional<Material>(Material::colored(*color)) : std::nullopt, options);
    EXPECT_EQ(stack.depth(), 0u);
    return s;
}

// Two meshes with the same indices and the same positions and normals, bit for bit (a float
// compare would let -0 equal 0 and fail on NaN).
inline void expect_same_mesh(const Mesh& a, const Mesh& b) {
    EXPECT_EQ(a.indices, b.indices);
    ASSERT_EQ(a.positions.size(), b.positions.size());
    ASSERT_EQ(a.normals.size(), b.normals.size());
    EXPECT_EQ(std::memcmp(a.positions.data(), b.positions.data(), a.positions.size() * sizeof(glm::vec3)), 0);
    EXPECT_EQ(std::memcmp(a.normals.data(), b.normals.data(), a.normals.size() * sizeof(glm::vec3)), 0);
}

inline std::size_t triangles(const Scene& s) {
    std::size_t n = 0;
    for (const Draw& d : s.draws) n += s.meshes[d.mesh].indices.size() / 3;
    return n;
}

// World-space triangle with its three vertex normals (rotated by the model matrix).
struct Tri {
    std::array<glm::dvec3, 3> p, n;
};

inline std::vector<Tri> world_triangles(const Scene& s) {
    std::vector<Tri> out;
    for (const Draw& d : s.draws) {
        const Mesh& m = s.meshes[d.mesh];
        for (std::size_t t = 0; t + 2 < m.indices.size(); t += 3) {
            Tri tri;
            for (int k = 0; k < 3; ++k) {
                const uint32_t i = m.indices[t + static_cast<std::size_t>(k)];
                tri.p[static_cast<std::size_t>(k)] = glm::dvec3(d.model * glm::dvec4(glm::dvec3(m.positions[i]), 1.0));
                tri.n[static_cast<std::size_t>(k)] = glm::normalize(glm::dmat3(d.model) * glm::dvec3(m.normals[i]));
            }
            out.push_back(tri);
        }
    }
    return out;
}

// Order-independent fingerprint of a triangle soup: each triangle rotated (winding kept) to
// start at its smallest vertex, coordinates rounded, then the list sorted.
inline std::vector<std::string> fingerprint(const std::vector<Tri>& tris, bool with_normals) {
    std::vector<std::string> out;
    for (const Tri& t : tris) {
        std::array<std::string, 3> v;
        for (std::size_t k = 0; k < 3; ++k) {
            std::ostringstream s;
            const auto r = [](double x) { return std::round(x * 1e4) / 1e4 + 0.0; };
            s << r(t.p[k].x) << ',' << r(t.p[k].y) << ',' << r(t.p[k].z);
            if (with_normals) s << '|' << r(t.n[k].x) << ',' << r(t.n[k].y) << ',' << r(t.n[k].z);
            v[k] = s.str();
        }
        const std::size_t first = static_cast<std::size_t>(std::min_element(v.begin(), v.end()) - v.begin());
        out.push_back(v[first] + ';' + v[(first + 1) % 3] + ';' + v[(first + 2) % 3]);
    }
    std::sort(out.begin(), out.end());
    return out;
}

inline double total_area(const std::vector<Tri>& tris) {
    double a = 0;
    for (const Tri& t : tris) a += 0.5 * glm::length(area_normal(t.p[0], t.p[1], t.p[2]));
    return a;
}

// Every mesh is something the renderer can draw: finite, in range, unit normals.
inline void expect_well_formed(const Scene& s) {
    for (const Draw& d : s.draws) {
        ASSERT_LT(d.mesh, s.meshes.size());
        const Mesh& m = s.meshes[d.mesh];
        ASSERT_EQ(m.normals.size(), m.positions.size());
        ASSERT_EQ(m.indices.size() % 3, 0u);
        ASSERT_FALSE(m.indices.empty());
        for (const uint32_t i : m.indices) ASSERT_LT(i, m.positions.size());
        for (const auto& p : m.positions) ASSERT_TRUE(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z));
        for (const auto& n : m.normals) ASSERT_NEAR(glm::length(n), 1.0f, 1e-4f);
    }
}

inline std::string read_text(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

// Fresh scratch directory under the build tree's temp area, removed on destruction.
class TempDir {
public:
    TempDir() : path_(fs::temp_directory_path() / ("lambert_test_import_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "_" +
                                                    ::testing::UnitTest::GetInstance()->current_test_info()->name())) {
        fs::remove_all(path_);
        fs::create_directories(path_);
    }
    ~TempDir() {
        std::error_code ec;
        fs::remove_all(path_, ec);
    }
    TempDir(const TempDir&) = delete;
    TempDir& operator=(const TempDir&) = delete;
    fs::path write(const std::string& name, const std::string& text) const {
        std::ofstream(path_ / name, std::ios::binary) << text;
        return path_ / name;
    }

private:
    fs::path path_;
};


}  // namespace lambert::test
