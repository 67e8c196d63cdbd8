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
    EXPECT_EQ(vertices("f 1 2 3\nf 2 4 3\n"), 6u);              // no `s`: flat (as Blender and f3d)
    EXPECT_EQ(vertices("s 1\nf 1 2 3\nf 2 4 3\n"), 4u);         // one group: smooth
    EXPECT_EQ(vertices("s 1\nf 1 2 3\ns 2\nf 2 4 3\n"), 6u);    // two groups: split along the crease
    EXPECT_EQ(vertices("s off\nf 1 2 3\nf 2 4 3\n"), 6u);       // off: flat
    EXPECT_EQ(vertices("f 1 2 3\nf 2 4 3\n", true), 6u);        // the flat option
    EXPECT_EQ(vertices("vn 0 0 1\nf 1//1 2//1 3//1\nf 2//1 4//1 3//1\n"), 4u);  // given normals kept
    EXPECT_EQ(vertices("f 1// 2// 3//\n"), 3u);                // empty normal slots
    EXPECT_THROW(vertices("f 1 2 5\n"), InputError);           // vertex index out of range
    EXPECT_THROW(vertices("f 1 2 -5\n"), InputError);
}

// The normals of the folded pair above, from the geometry: the first triangle's is +Z, the
// second's (1,1,1)-(1,0,0) x (0,1,0)-(1,0,0) = (-1, -1, 1), normalized; the faces meet at
// acos(1/sqrt(3)) = 54.7 degrees. Smoothing weights each face by its area (its cross product's
// length): at the shared corners (0, 0, 1) + (-1, -1, 1) = (-1, -1, 2), normalized.
TEST(Import, ObjNormalsFollowGroupsOrTheCreaseAngle) {
    TempDir dir;
    const std::string file = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 1\n";
    const glm::dvec3 up(0, 0, 1), tilted = glm::normalize(glm::dvec3(-1, -1, 1)), shared = glm::normalize(glm::dvec3(-1, -1, 2));
    // The normal at every corner, keyed by (position, the triangle's own normal is +Z).
    const auto normals = [&](const std::string& text, ImportOptions o) {
        const Scene s = load(dir.write("n.obj", file + text), std::nullopt, o);
        std::map<std::pair<std::array<float, 3>, bool>, glm::dvec3> out;
        const Mesh& m = s.meshes.at(0);
        for (std::size_t t = 0; t < m.indices.size(); t += 3) {
            const glm::dvec3 a(m.positions[m.indices[t]]), b(m.positions[m.indices[t + 1]]), c(m.positions[m.indices[t + 2]]);
            const bool first = glm::normalize(glm::cross(b - a, c - a)).z > 0.99;
            for (int k = 0; k < 3; ++k) {
                const glm::vec3 p = m.positions[m.indices[t + k]];
                out[{{p.x, p.y, p.z}, first}] = glm::dvec3(m.normals[m.indices[t + k]]);
            }
        }
        return out;
    };
    const auto expect = [&](const std::string& text, ImportOptions o, bool smooth, const std::string& what) {
        const auto n = normals(text, o);
        ASSERT_EQ(n.size(), 6u) << what;
        for (const auto& [key, normal] : n) {
            const bool edge = key.first == std::array<float, 3>{1, 0, 0} || key.first == std::array<float, 3>{0, 1, 0};
            const glm::dvec3 want = smooth && edge ? shared : key.second ? up : tilted;
            EXPECT_LT(glm::length(normal - want), 1e-6) << what << " at " << key.first[0] << "," << key.first[1] << ","
                                                        << key.first[2];
        }
    };
    const std::string faces = "f 1 2 3\nf 2 4 3\n";
    ImportOptions none, crease_50, crease_60, crease_180, flat;
    crease_50.obj_smooth_angle = 50.0;
    crease_60.obj_smooth_angle = 60.0;
    crease_180.obj_smooth_angle = 180.0;
    flat.obj_flat_normals = true;
    expect(faces, none, false, "no s: flat");
    expect("s 1\n" + faces, none, true, "one group: smooth");
    expect("s off\n" + faces, none, false, "s off: flat");
    expect("s 1\n" + faces, flat, false, "--flat-normals over a group");
    expect(faces, crease_60, true, "crease 60 > 54.7: smooth across the fold");
    expect(faces, crease_50, false, "crease 50 < 54.7: a hard edge");
    expect("s 1\nf 1 2 3\ns 2\nf 2 4 3\n", crease_60, true, "the crease angle decides over the groups");
    // 180 degrees smooths exactly as one group does (the same sums in the same order).
    const auto a = normals(faces, crease_180), b = normals("s 1\n" + faces, none);
    EXPECT_EQ(a, b);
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


// The material of each (object, material) draw, by the material's name.
std::map<std::string, Material> materials_by_name(const Scene& s) {
    std::map<std::string, Material> out;
    for (const Draw& d : s.draws) {
        const std::string& name = s.meshes[d.mesh].name;
        out[name.substr(name.find('/') + 1)] = d.material;
    }
    return out;
}

void expect_near(const glm::dvec3& got, const glm::dvec3& want, const char* what) {
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(got[c], want[c], 1e-6) << what << " component " << c;
}

// Ka (0 0 0 = Kd), Kd, Ks and Ns (only with illum >= 2), Ke, clamping.
TEST(Import, ObjMtlClassicMaterial) {
    TempDir dir;
    dir.write("m.mtl",
              "newmtl kd_only\nKd 0.5 0.25 0.125\n"
              "newmtl ka_zero\nKa 0 0 0\nKd 0.3 0.6 0.9\nKs 0 0 0\n"
              "newmtl full\nKa 0.1 0.2 0.3\nKd 0.5 0.5 0.5\nKs 0.9 0.8 0.7\nNs 250\nillum 2\n"
              "newmtl illum1\nKd 0.5 0.5 0.5\nKs 0.9 0.8 0.7\nNs 50\nillum 1\n"
              "newmtl illum0\nKd 0.5 0.5 0.5\nKs 0.9 0.8 0.7\nNs 50\nillum 0\n"
              "newmtl no_illum\nKd 0.5 0.5 0.5\nKs 0.9 0.8 0.7\nNs 50\n"
              "newmtl illum3\nKd 0.5 0.5 0.5\nKs 1 1 1\nNs 10\nillum 3\n"
              "newmtl glow\nKd 1.5 -1 0.5\nKa 2 2 2\nKe 2 0.5 0\nillum 2\nKs 3 0 0\n");
    std::string obj = "mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\n";
    for (const char* m : {"kd_only", "ka_zero", "full", "illum1", "illum0", "no_illum", "illum3", "glow"})
        obj += std::string("o ") + m + "\nusemtl " + m + "\nf 1 2 3\n";
    const auto by = materials_by_name(load(dir.write("m.obj", obj)));
    ASSERT_EQ(by.size(), 8u);

    const Material& kd = by.at("kd_only");
    expect_near(kd.diffuse, {0.5, 0.25, 0.125}, "Kd");
    expect_near(kd.ambient, {0.5, 0.25, 0.125}, "an absent Ka is Kd");
    EXPECT_EQ(kd.specular, glm::dvec3(0.0));
    EXPECT_EQ(kd.emission, glm::dvec3(0.0));
    EXPECT_EQ(kd.shininess, 0.0);
    expect_near(by.at("ka_zero").ambient, {0.3, 0.6, 0.9}, "Ka 0 0 0 is Kd");

    const Material& f = by.at("full");
    expect_near(f.ambient, {0.1, 0.2, 0.3}, "Ka");
    expect_near(f.diffuse, {0.5, 0.5, 0.5}, "Kd");
    expect_near(f.specular, {0.9, 0.8, 0.7}, "Ks with illum 2");
    EXPECT_EQ(f.shininess, 250.0) << "Ns with illum 2, no limit of 128";
    EXPECT_EQ(f.emission, glm::dvec3(0.0));

    for (const char* m : {"illum1", "illum0", "no_illum"}) {
        SCOPED_TRACE(m);
        EXPECT_EQ(by.at(m).specular, glm::dvec3(0.0)) << "illum 0 and 1 have no highlight";
        EXPECT_EQ(by.at(m).shininess, 0.0);
    }
    expect_near(by.at("illum3").specular, {1, 1, 1}, "illum 3 has a highlight");
    EXPECT_EQ(by.at("illum3").shininess, 10.0);

    const Material& g = by.at("glow");
    expect_near(g.diffuse, {1, 0, 0.5}, "Kd clamped to [0, 1]");
    expect_near(g.ambient, {1, 1, 1}, "Ka clamped to [0, 1]");
    expect_near(g.specular, {1, 0, 0}, "Ks clamped to [0, 1]");
    expect_near(g.emission, {2, 0.5, 0}, "Ke is the emission (an intensity, not clamped to 1)");
}

TEST(Import, ObjMtlBadValuesAreRefused) {
    TempDir dir;
    const auto refused = [&](const std::string& mtl, const std::string& expect) {
        SCOPED_TRACE(mtl);
        dir.write("bad.mtl", "newmtl bad\n" + mtl);
        try {
            load(dir.write("bad.obj", "mtllib bad.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl bad\nf 1 2 3\n"));
            ADD_FAILURE() << "no InputError";
        } catch (const InputError& e) {
            EXPECT_NE(std::string(e.what()).find("material 'bad': " + expect), std::string::npos) << e.what();
        }
    };
    refused("Ns -1\nillum 2\n", "Ns must be >= 0");
    // tinyobjloader reads "nan" and "inf" as 0; a number beyond float's range is infinite.
    refused("Ks 1e39 0 0\nillum 2\n", "Ks is not finite");
    refused("Ke 0 1e39 0\n", "Ke is not finite");
    refused("Ka 0 0 -1e39\n", "Ka is not finite");
    refused("Kd 1e39 0 0\n", "Kd is not finite");
    refused("Ns 1e39\nillum 2\n", "Ns is not finite");
}

// The models of assets/ keep the material they always had: ambient = diffuse = Kd, nothing else.
TEST(Import, ObjAssetsKeepTheirOldColours) {
    for (const char* rel : {"obj-edge/cube.obj", "obj-edge/cornell_box.obj", "obj-edge/concave_polygon.obj"}) {
        SCOPED_TRACE(rel);
        for (const Draw& d : load(model_path(rel)).draws) EXPECT_EQ(d.material, Material::colored(d.material.diffuse));
    }
}
