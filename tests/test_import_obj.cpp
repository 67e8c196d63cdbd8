// Model import, OBJ: indices, polygons (ear clipping), smoothing groups, materials.
// CPU only: import_model is called directly on the copies under assets/models and tests/data.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "scene/input_error.hpp"
#include "support/import_util.hpp"

using namespace lambert;
using namespace lambert::test;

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
    for (const Draw& d : s.draws) colours.insert({d.material.diffuse.r, d.material.diffuse.g, d.material.diffuse.b});
    EXPECT_EQ(colours, (std::set<std::array<double, 3>>{{1, 1, 1}, {1, 0, 0}, {0, 1, 0}}));
    // A missing .mtl is not an error: the default colour.
    const Scene m = load(bad_dir() / "obj/tinyobj_missing_material_file.obj");
    for (const Draw& d : m.draws) {
        EXPECT_EQ(d.material, Draw{}.material);
    }
}

