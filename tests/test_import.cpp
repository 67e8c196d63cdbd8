// Model import (glTF, GLB, OBJ): geometry, hierarchy, materials and the malformed-file corpus.
// CPU only: import_model is called directly on the copies under assets/models and tests/data.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <glm/geometric.hpp>

#include "scene/input_error.hpp"
#include "scene/mesh_tools.hpp"
#include "scene/model_import.hpp"

namespace fs = std::filesystem;
using namespace lambert;

namespace {

fs::path model_path(const std::string& rel) { return fs::path(LAMBERT_SOURCE_DIR) / "assets/models" / rel; }
fs::path bad_dir() { return fs::path(LAMBERT_SOURCE_DIR) / "tests/data/bad"; }

Scene load(const fs::path& p, std::optional<glm::dvec3> color = {}, ImportOptions options = {}) {
    Scene s;
    ModelStack stack;
    import_model(p, stack, s, color, options);
    EXPECT_EQ(stack.depth(), 0u);
    return s;
}

std::size_t triangles(const Scene& s) {
    std::size_t n = 0;
    for (const Draw& d : s.draws) n += s.meshes[d.mesh].indices.size() / 3;
    return n;
}

// World-space triangle with its three vertex normals (rotated by the model matrix).
struct Tri {
    std::array<glm::dvec3, 3> p, n;
};

std::vector<Tri> world_triangles(const Scene& s) {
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
std::vector<std::string> fingerprint(const std::vector<Tri>& tris, bool with_normals) {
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

double total_area(const std::vector<Tri>& tris) {
    double a = 0;
    for (const Tri& t : tris) a += 0.5 * glm::length(area_normal(t.p[0], t.p[1], t.p[2]));
    return a;
}

// Every mesh is something the renderer can draw: finite, in range, unit normals.
void expect_well_formed(const Scene& s) {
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

std::string read_text(const fs::path& p) {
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

}  // namespace

// ---- glTF / GLB ----

TEST(Import, TriangleCountsOfEveryModel) {
    const std::map<std::string, std::size_t> expected = {
        {"box/Box.gltf", 12},
        {"box/Box.glb", 12},
        {"box-interleaved/BoxInterleaved.gltf", 12},
        {"box-interleaved/BoxInterleaved.glb", 12},
        {"suzanne/Suzanne.gltf", 3936},
        {"simple-meshes/SimpleMeshes.gltf", 2},
        {"simple-sparse-accessor/SimpleSparseAccessor.gltf", 12},
        {"triangle-without-indices/TriangleWithoutIndices.gltf", 1},
        {"two-sided-plane/TwoSidedPlane.gltf", 2},
        {"mesh-primitive-mode/Mesh_PrimitiveMode_04.gltf", 2},
        {"mesh-primitive-mode/Mesh_PrimitiveMode_05.gltf", 2},
        {"mesh-primitive-mode/Mesh_PrimitiveMode_06.gltf", 2},
        {"mesh-primitive-mode/Mesh_PrimitiveMode_11.gltf", 2},
        {"mesh-primitive-mode/Mesh_PrimitiveMode_12.gltf", 2},
        {"mesh-primitive-mode/Mesh_PrimitiveMode_13.gltf", 2},
        {"mesh-primitive-mode/Mesh_PrimitiveMode_14.gltf", 2},
        {"mesh-primitive-mode/Mesh_PrimitiveMode_15.gltf", 2},
        {"spot-obj/spot.obj", 5856},
        {"obj-edge/cube.obj", 12},
        {"obj-edge/trimesh_cube.OBJ", 12},
        {"obj-edge/trimesh_negative_indices.obj", 12},
        {"obj-edge/concave_polygon.obj", 64},
        {"obj-edge/cornell_box.obj", 36},
        {"obj-edge/smoothing-group-two-squares.obj", 3},
        {"obj-edge/catmark_torus_creases0.obj", 64},
        {"obj-edge/leading-decimal-dot-issue-201.obj", 1},
        {"obj-edge/leading-zero-in-exponent-notation-issue-210.obj", 1},
        {"obj-edge/number_formats.obj", 1},
        {"obj-edge/multiple_spaces.obj", 1},
        {"obj-edge/trimesh_polygonfaces.obj", 3},
    };
    for (const auto& [rel, count] : expected) {
        SCOPED_TRACE(rel);
        const Scene s = load(model_path(rel));
        EXPECT_EQ(triangles(s), count);
        expect_well_formed(s);
    }
}

TEST(Import, MeshUsedByTwoNodesIsStoredOnce) {
    const Scene s = load(model_path("simple-meshes/SimpleMeshes.gltf"));
    ASSERT_EQ(s.draws.size(), 2u);
    EXPECT_EQ(s.meshes.size(), 1u);
    EXPECT_EQ(s.draws[0].mesh, s.draws[1].mesh);
    EXPECT_NE(s.draws[0].model, s.draws[1].model);  // the second node is translated
}

TEST(Import, NodeTransformsComposeWithTheStack) {
    Scene s;
    ModelStack stack;
    stack.translate({1, 2, 3});
    const glm::dmat4 before = stack.top();
    import_model(model_path("box/Box.gltf"), stack, s, std::nullopt, {});
    EXPECT_EQ(stack.depth(), 0u);
    EXPECT_EQ(stack.top(), before);
    ASSERT_EQ(s.draws.size(), 1u);
    // Box.gltf: root node matrix = rotation of -90 degrees about X (Y-up to Z-up), child has the mesh.
    const glm::dmat4 node(1, 0, 0, 0, 0, 0, -1, 0, 0, 1, 0, 0, 0, 0, 0, 1);
    const glm::dmat4 want = before * node;
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) EXPECT_NEAR(s.draws[0].model[c][r], want[c][r], 1e-12);
}

TEST(Import, GlbAndInterleavedGiveTheSameBox) {
    const auto box = fingerprint(world_triangles(load(model_path("box/Box.gltf"))), true);
    EXPECT_EQ(fingerprint(world_triangles(load(model_path("box/Box.glb"))), true), box);
    EXPECT_EQ(fingerprint(world_triangles(load(model_path("box-interleaved/BoxInterleaved.gltf"))), false),
              fingerprint(world_triangles(load(model_path("box-interleaved/BoxInterleaved.glb"))), false));
    // BoxInterleaved is Box with POSITION and NORMAL interleaved in one byteStride view.
    EXPECT_EQ(fingerprint(world_triangles(load(model_path("box-interleaved/BoxInterleaved.gltf"))), true), box);
}

TEST(Import, NonIndexedTriangle) {
    const Scene s = load(model_path("triangle-without-indices/TriangleWithoutIndices.gltf"));
    ASSERT_EQ(s.meshes.size(), 1u);
    EXPECT_EQ(s.meshes[0].positions.size(), 3u);
    EXPECT_EQ(s.meshes[0].indices, (std::vector<uint32_t>{0, 1, 2}));
}

TEST(Import, SparseAccessorValuesAreApplied) {
    const Scene s = load(model_path("simple-sparse-accessor/SimpleSparseAccessor.gltf"));
    ASSERT_EQ(s.meshes.size(), 1u);
    // Decode the file's own buffer: 14 base positions at byte 72, 3 sparse u16 indices at 240,
    // their replacement VEC3 values at 248. Flat normals un-index the mesh, so look positions up.
    const std::string bin = read_text(model_path("simple-sparse-accessor/SimpleSparseAccessor.bin"));
    ASSERT_EQ(bin.size(), 284u);
    std::vector<glm::vec3> want(14);
    std::memcpy(want.data(), bin.data() + 72, 14 * sizeof(glm::vec3));
    uint16_t idx[3];
    std::memcpy(idx, bin.data() + 240, sizeof idx);
    glm::vec3 val[3];
    std::memcpy(val, bin.data() + 248, sizeof val);
    for (int k = 0; k < 3; ++k) {
        ASSERT_LT(idx[k], 14);
        EXPECT_NE(want[idx[k]], val[k]);  // the substitution changes something
        want[idx[k]] = val[k];
    }
    const auto& got = s.meshes[0].positions;
    for (const glm::vec3& w : want) EXPECT_NE(std::find(got.begin(), got.end(), w), got.end()) << w.x << ',' << w.y;
    for (const glm::vec3& g : got) EXPECT_NE(std::find(want.begin(), want.end(), g), want.end()) << g.x << ',' << g.y;
}

// Missing normals: every triangle gets its own vertices with the face normal, pointing to the
// side from which the triangle runs counter-clockwise.
void expect_flat(const Scene& s) {
    const auto tris = world_triangles(s);
    ASSERT_FALSE(tris.empty());
    for (const Tri& t : tris) {
        const glm::dvec3 face = area_normal(t.p[0], t.p[1], t.p[2]);
        if (glm::length(face) < 1e-9) continue;
        for (const glm::dvec3& n : t.n) {
            EXPECT_NEAR(glm::dot(n, t.p[1] - t.p[0]), 0.0, 1e-5);
            EXPECT_NEAR(glm::dot(n, t.p[2] - t.p[0]), 0.0, 1e-5);
            EXPECT_GT(glm::dot(n, face), 0.0);
        }
    }
}

TEST(Import, FlatNormalsArePerpendicularToTheirTriangles) {
    expect_flat(load(model_path("simple-meshes/SimpleMeshes.gltf")));
    expect_flat(load(model_path("triangle-without-indices/TriangleWithoutIndices.gltf")));
    ImportOptions flat;
    flat.obj_flat_normals = true;
    const Scene spot = load(model_path("spot-obj/spot.obj"), std::nullopt, flat);
    EXPECT_EQ(spot.meshes[0].positions.size(), 3 * triangles(spot));
    expect_flat(spot);
}

TEST(Import, ObjWithoutNormalsIsSmoothByDefault) {
    const Scene s = load(model_path("spot-obj/spot.obj"));
    ASSERT_EQ(s.meshes.size(), 1u);
    EXPECT_LT(s.meshes[0].positions.size(), triangles(s));  // vertices are shared
    std::size_t agree = 0;
    const auto tris = world_triangles(s);
    for (const Tri& t : tris)
        for (const glm::dvec3& n : t.n) agree += glm::dot(n, area_normal(t.p[0], t.p[1], t.p[2])) > 0.0;
    EXPECT_GT(agree, tris.size() * 3 * 97 / 100);  // smooth normals lean towards the faces
}

TEST(Import, StripsAndFansMatchTheTrianglesVersion) {
    const auto reference = world_triangles(load(model_path("mesh-primitive-mode/Mesh_PrimitiveMode_06.gltf")));
    ASSERT_EQ(reference.size(), 2u);
    const glm::dvec3 facing = glm::normalize(area_normal(reference[0].p[0], reference[0].p[1], reference[0].p[2]));
    for (const char* file : {"04", "05", "11", "12", "13", "14", "15"}) {
        SCOPED_TRACE(file);
        const auto tris = world_triangles(load(model_path(std::string("mesh-primitive-mode/Mesh_PrimitiveMode_") + file + ".gltf")));
        ASSERT_EQ(tris.size(), reference.size());
        EXPECT_NEAR(total_area(tris), total_area(reference), 1e-6);
        for (const Tri& t : tris) EXPECT_GT(glm::dot(area_normal(t.p[0], t.p[1], t.p[2]), facing), 0.0);  // same winding
    }
}

TEST(Import, PointAndLineModesAreRefused) {
    for (const char* file : {"00", "01", "02", "03", "07", "08", "09", "10"}) {
        const std::string name = std::string("Mesh_PrimitiveMode_") + file + ".gltf";
        SCOPED_TRACE(name);
        try {
            load(model_path("mesh-primitive-mode/" + name));
            ADD_FAILURE() << "no InputError";
        } catch (const InputError& e) {
            EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
            EXPECT_NE(std::string(e.what()).find("is not supported: lambert draws triangles only"), std::string::npos) << e.what();
        }
    }
}

TEST(Import, MaterialColourDoubleSidedAndOverride) {
    const Scene box = load(model_path("box/Box.gltf"));
    EXPECT_NEAR(box.draws[0].color.r, 0.8, 1e-6);
    EXPECT_EQ(box.draws[0].color.g, 0.0);
    EXPECT_FALSE(box.draws[0].double_sided);
    EXPECT_TRUE(load(model_path("two-sided-plane/TwoSidedPlane.gltf")).draws[0].double_sided);
    const glm::dvec3 teal(0.1, 0.6, 0.5);
    for (const char* rel : {"box/Box.gltf", "obj-edge/cube.obj"})
        for (const Draw& d : load(model_path(rel), teal).draws) EXPECT_EQ(d.color, teal);
}

// A one-triangle glTF with its buffer in a data URI; `nodes` and `extra` are spliced in.
std::string tiny_gltf(const std::string& nodes, const std::string& extra = "") {
    // 3 float positions (0,0,0) (1,0,0) (0,1,0), base64.
    const std::string b64 = "AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAA";
    return R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],"nodes":)" + nodes +
           R"(,"meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}],"accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3"}],)"
           R"("bufferViews":[{"buffer":0,"byteLength":36}],"buffers":[{"byteLength":36,"uri":"data:application/octet-stream;base64,)" +
           b64 + "\"}]" + extra + "}";
}

TEST(Import, DirectionalLightPointsAlongTheNodesPlusZ) {
    TempDir dir;
    // Node 0 turns 90 degrees about X: its +Z axis becomes -Y.
    const std::string nodes = R"([{"rotation":[0.7071067811865476,0,0,0.7071067811865476],"children":[1],)"
                              R"("extensions":{"KHR_lights_punctual":{"light":0}}},{"mesh":0}])";
    const std::string lights = R"(,"extensionsUsed":["KHR_lights_punctual"],"extensions":{"KHR_lights_punctual":{"lights":[)"
                               R"({"type":"directional","color":[1,0.5,0.25],"intensity":2},{"type":"point"}]}})";
    const Scene s = load(dir.write("light.gltf", tiny_gltf(nodes, lights)));
    ASSERT_EQ(s.lighting.lights.size(), 1u);
    EXPECT_NEAR(s.lighting.lights[0].direction.x, 0.0, 1e-12);
    EXPECT_NEAR(s.lighting.lights[0].direction.y, -1.0, 1e-12);
    EXPECT_NEAR(s.lighting.lights[0].direction.z, 0.0, 1e-12);
    EXPECT_EQ(s.lighting.lights[0].diffuse, glm::dvec3(2.0, 1.0, 0.5));
}

TEST(Import, DeepHierarchyIsLimited) {
    TempDir dir;
    const auto chain = [](int n) {
        std::string s = "[";
        for (int i = 0; i < n; ++i) s += (i ? "," : "") + (i + 1 < n ? R"({"children":[)" + std::to_string(i + 1) + "]}" : std::string(R"({"mesh":0})"));
        return s + "]";
    };
    EXPECT_EQ(triangles(load(dir.write("ok.gltf", tiny_gltf(chain(900))))), 1u);
    try {
        load(dir.write("deep.gltf", tiny_gltf(chain(5000))));
        ADD_FAILURE() << "no InputError";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("deeper than"), std::string::npos) << e.what();
    }
}

TEST(Import, GeometryChangingRequiredExtensionIsRefused) {
    TempDir dir;
    const std::string ext = R"(,"extensionsUsed":["KHR_draco_mesh_compression"],"extensionsRequired":["KHR_draco_mesh_compression"])";
    try {
        load(dir.write("draco.gltf", tiny_gltf(R"([{"mesh":0}])", ext)));
        ADD_FAILURE() << "no InputError";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("KHR_draco_mesh_compression"), std::string::npos) << e.what();
    }
}

TEST(Import, DeeplyNestedJsonIsRefused) {
    TempDir dir;
    const std::string nest = std::string(100000, '[') + std::string(100000, ']');
    EXPECT_THROW(load(dir.write("nest.gltf", tiny_gltf(R"([{"mesh":0}])", R"(,"extras":)" + nest))), InputError);
}

TEST(Import, FailureLeavesSceneAndStackUnchanged) {
    Scene s;
    ModelStack stack;
    import_model(model_path("box/Box.gltf"), stack, s, std::nullopt, {});
    stack.push();
    stack.scale({2, 2, 2});
    const glm::dmat4 top = stack.top();
    EXPECT_THROW(import_model(bad_dir() / "gltf/IndexOutOfRange.gltf", stack, s, std::nullopt, {}), InputError);
    EXPECT_THROW(import_model(bad_dir() / "obj/assimp_malformed_oob_indices.obj", stack, s, std::nullopt, {}), InputError);
    EXPECT_EQ(stack.depth(), 1u);
    EXPECT_EQ(stack.top(), top);
    EXPECT_EQ(s.meshes.size(), 1u);
    EXPECT_EQ(s.draws.size(), 1u);
}

TEST(Import, UnknownExtensionAndMissingFile) {
    EXPECT_THROW(load(model_path("box/LICENSE.md")), InputError);
    try {
        load(model_path("box/does-not-exist.glb"));
        ADD_FAILURE();
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("does-not-exist.glb"), std::string::npos);
    }
}

// ---- OBJ ----

// The file with every negative (relative) index rewritten as the absolute one it stands for.
std::string absolute_indices(const std::string& text) {
    std::istringstream in(text);
    std::ostringstream out;
    long counts[3] = {0, 0, 0};  // v, vt, vn seen so far
    for (std::string line; std::getline(in, line);) {
        std::istringstream words(line);
        std::string head;
        words >> head;
        if (head == "v") ++counts[0];
        else if (head == "vt") ++counts[1];
        else if (head == "vn") ++counts[2];
        if (head != "f") {
            out << line << '\n';
            continue;
        }
        out << 'f';
        for (std::string corner; words >> corner;) {
            out << ' ';
            std::size_t slot = 0, at = 0;
            while (at <= corner.size()) {
                const std::size_t end = std::min(corner.find('/', at), corner.size());
                const std::string num = corner.substr(at, end - at);
                if (!num.empty()) {
                    const long v = std::stol(num);
                    out << (v < 0 ? counts[slot] + 1 + v : v);
                }
                if (end < corner.size()) out << '/';
                at = end + 1;
                ++slot;
            }
        }
        out << '\n';
    }
    return out.str();
}

TEST(Import, ObjNegativeIndicesEqualThePositiveVersion) {
    TempDir dir;
    const std::string text = read_text(model_path("obj-edge/trimesh_negative_indices.obj"));
    const std::string positive = absolute_indices(text);
    ASSERT_NE(text.find("\nf -"), std::string::npos);
    ASSERT_EQ(positive.find("\nf -"), std::string::npos);
    const Scene a = load(model_path("obj-edge/trimesh_negative_indices.obj"));
    const Scene b = load(dir.write("positive.obj", positive));
    EXPECT_EQ(triangles(a), 12u);
    EXPECT_EQ(fingerprint(world_triangles(a), true), fingerprint(world_triangles(b), true));
}

TEST(Import, ConcavePolygonIsTriangulatedExactly) {
    // Parse the polygon from the file itself: positions, then the one face's vertex list.
    std::vector<glm::dvec3> v, polygon;
    std::istringstream in(read_text(model_path("obj-edge/concave_polygon.obj")));
    for (std::string line; std::getline(in, line);) {
        std::istringstream w(line);
        std::string head;
        w >> head;
        if (head == "v") {
            glm::dvec3 p;
            w >> p.x >> p.y >> p.z;
            v.push_back(p);
        } else if (head == "f") {
            for (std::string c; w >> c;) polygon.push_back(v.at(static_cast<std::size_t>(std::stol(c)) - 1));
        }
    }
    ASSERT_EQ(polygon.size(), 66u);
    glm::dvec3 newell(0.0);  // twice the signed area vector of the planar polygon
    for (std::size_t i = 0; i < polygon.size(); ++i) newell += glm::cross(polygon[i], polygon[(i + 1) % polygon.size()]);
    const auto tris = world_triangles(load(model_path("obj-edge/concave_polygon.obj")));
    ASSERT_EQ(tris.size(), polygon.size() - 2);
    EXPECT_NEAR(total_area(tris), 0.5 * glm::length(newell), 1e-5 * glm::length(newell));  // float positions
    for (const Tri& t : tris) EXPECT_GE(glm::dot(area_normal(t.p[0], t.p[1], t.p[2]), newell), 0.0);  // no flipped ear
}

TEST(Import, EarClippingRandomStarPolygons) {
    // Star-shaped polygons (random radius per angle) are simple but very concave.
    uint32_t seed = 12345;
    const auto rnd = [&] { return (seed = seed * 1664525u + 1013904223u) / 4294967296.0; };
    for (int trial = 0; trial < 300; ++trial) {
        const std::size_t n = 3 + static_cast<std::size_t>(rnd() * 60);
        std::vector<glm::dvec3> poly;
        double want = 0;
        for (std::size_t i = 0; i < n; ++i) {
            const double a = 2 * 3.141592653589793 * static_cast<double>(i) / static_cast<double>(n), r = 0.1 + rnd();
            poly.emplace_back(r * std::cos(a), r * std::sin(a), 0.0);
        }
        for (std::size_t i = 0; i < n; ++i) want += 0.5 * glm::cross(poly[i], poly[(i + 1) % n]).z;
        const auto idx = triangulate_polygon(poly);
        ASSERT_EQ(idx.size(), 3 * (n - 2));
        double got = 0;
        for (std::size_t t = 0; t < idx.size(); t += 3) {
            const double z = 0.5 * area_normal(poly[idx[t]], poly[idx[t + 1]], poly[idx[t + 2]]).z;
            EXPECT_GE(z, -1e-12) << "trial " << trial;
            got += z;
        }
        EXPECT_NEAR(got, want, 1e-9) << "trial " << trial;
    }
}

TEST(Import, ObjSmoothingGroups) {
    TempDir dir;
    // Two triangles folded along the shared edge 1-2.
    const std::string geometry = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 1\n";
    const auto vertices = [&](const std::string& faces, bool flat = false) {
        ImportOptions o;
        o.obj_flat_normals = flat;
        return load(dir.write("s.obj", geometry + faces), std::nullopt, o).meshes.at(0).positions.size();
    };
    EXPECT_EQ(vertices("f 1 2 3\nf 2 4 3\n"), 4u);              // no `s`: smooth everywhere
    EXPECT_EQ(vertices("s 1\nf 1 2 3\nf 2 4 3\n"), 4u);         // one group: smooth
    EXPECT_EQ(vertices("s 1\nf 1 2 3\ns 2\nf 2 4 3\n"), 6u);    // two groups: split along the crease
    EXPECT_EQ(vertices("s off\nf 1 2 3\nf 2 4 3\n"), 6u);       // off: flat
    EXPECT_EQ(vertices("f 1 2 3\nf 2 4 3\n", true), 6u);        // the flat option
    EXPECT_EQ(vertices("vn 0 0 1\nf 1//1 2//1 3//1\nf 2//1 4//1 3//1\n"), 4u);  // given normals kept
    EXPECT_EQ(vertices("f 1// 2// 3//\n"), 3u);                // empty normal slots
    EXPECT_THROW(vertices("f 1 2 5\n"), InputError);           // vertex index out of range
    EXPECT_THROW(vertices("f 1 2 -5\n"), InputError);
}

TEST(Import, ObjMaterialsGiveKdPerDraw) {
    const Scene s = load(model_path("obj-edge/cube.obj"));
    std::set<std::array<double, 3>> colours;
    for (const Draw& d : s.draws) colours.insert({d.color.r, d.color.g, d.color.b});
    EXPECT_EQ(colours, (std::set<std::array<double, 3>>{{1, 1, 1}, {1, 0, 0}, {0, 1, 0}}));
    // A missing .mtl is not an error: the default colour.
    const Scene m = load(bad_dir() / "obj/tinyobj_missing_material_file.obj");
    for (const Draw& d : m.draws) {
        EXPECT_EQ(d.color, Draw{}.color);
    }
}

// ---- the malformed corpus: InputError naming the file, or (where usable) a correct import ----

std::vector<std::string> bad_files() {
    std::vector<std::string> out;
    for (const auto& e : fs::recursive_directory_iterator(bad_dir())) {
        std::string ext = e.path().extension().string();
        std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
        if (ext == ".obj" || ext == ".gltf" || ext == ".glb") out.push_back(fs::relative(e.path(), bad_dir()).generic_string());
    }
    std::sort(out.begin(), out.end());
    return out;
}

// The files of the corpus that are in fact usable, with their triangle counts.
const std::map<std::string, std::size_t>& usable_bad_files() {
    static const std::map<std::string, std::size_t> usable = {
        // A buffer given by data URI instead of the BIN chunk is allowed.
        {"glb/sdk_CubeNoBuffer.glb", 12},
        {"glb/tinygltf_zero-sized-bin-chunk-issue-440.glb", 1},
        // Their faults lie in texture fields, which are ignored.
        {"gltf/assimp_texcoord_crash.gltf", 10},
        {"gltf/wrongTypes/badExtension.gltf", 12},
        {"gltf/wrongTypes/badNumber.gltf", 12},
        {"gltf/wrongTypes/badUint.gltf", 12},
        // A scene name that is a number; a pbrMetallicRoughness that is an array (default colour).
        {"gltf/wrongTypes/badString.gltf", 12},
        {"gltf/wrongTypes/badObject.gltf", 12},
        // An empty `f` line and an unknown material (default colour).
        {"obj/assimp_malformed2_missing_material.obj", 10},
        {"obj/assimp_box_without_lineending.obj", 12},
        {"obj/tinyobj_issue-161-inconsistent-f.obj", 12},
        {"obj/tinyobj_issue-295-trianguation-failure.obj", 0},
        {"obj/tinyobj_missing_material_file.obj", 36},
        {"obj/trimesh_nancolor.obj", 12},  // NaN in vertex colours, which are ignored
        {"obj/trimesh_notenoughindices.obj", 1},  // the two-vertex face is dropped
        {"obj/trimesh_obj_with_no_face_in_chunk.obj", 1},
    };
    return usable;
}

class ImportBadCorpus : public ::testing::TestWithParam<std::string> {};

TEST_P(ImportBadCorpus, ThrowsInputErrorNamingTheFileOrImportsCorrectly) {
    const fs::path p = bad_dir() / GetParam();
    const auto usable = usable_bad_files().find(GetParam());
    try {
        const Scene s = load(p);
        ASSERT_NE(usable, usable_bad_files().end()) << "imported without error: " << triangles(s) << " triangles";
        if (usable->second != 0) {
            EXPECT_EQ(triangles(s), usable->second);
        }
        expect_well_formed(s);
    } catch (const InputError& e) {
        EXPECT_EQ(usable, usable_bad_files().end()) << "refused a usable file: " << e.what();
        EXPECT_NE(std::string(e.what()).find(p.filename().string()), std::string::npos) << e.what();
        std::printf("[ message  ] %s\n", e.what());
    }
}

INSTANTIATE_TEST_SUITE_P(Files, ImportBadCorpus, ::testing::ValuesIn(bad_files()), [](const auto& param_info) {
    std::string name = param_info.param;
    for (char& c : name)
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
    return name;
});

TEST(ImportBadCorpusListing, HasEveryFile) { EXPECT_GE(bad_files().size(), 59u); }
