// The fast OBJ parser against the reference (prepare_text + tinyobjloader's LoadObj): wherever
// the fast one answers, its attributes, shapes and materials are those of the reference bit for
// bit (scene/obj_parse.hpp), on every OBJ file of the repository and on generated text; it
// answers for the forms real files use and declines the others. CPU only.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "scene/input_error.hpp"
#include "scene/obj_parse.hpp"
#include "support/import_util.hpp"

using namespace lambert;
using namespace lambert::test;

namespace {

struct Outcome {
    std::optional<ObjText> fast;
    std::optional<ObjText> reference;  // nullopt: refused
    std::string refusal;
};

Outcome parse_both(const fs::path& path) {
    InputFiles files;
    const InputFile& obj = files.open(path, uint64_t{1} << 30);
    std::string_view text = *obj.bytes;
    if (text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);
    Outcome o;
    o.fast = parse_obj_fast(text, files, obj, 1000);
    InputFiles files2;
    const InputFile& obj2 = files2.open(path, uint64_t{1} << 30);
    try {
        o.reference = parse_obj_reference(text, obj2.name, files2, obj2, 1000);
    } catch (const InputError& e) {
        o.refusal = e.what();
    }
    return o;
}

// Every fast answer is the reference's; returns whether the fast parser answered.
bool expect_agree(const fs::path& path) {
    const Outcome o = parse_both(path);
    if (!o.fast) return false;
    EXPECT_TRUE(o.reference) << path << ": the fast parser accepted what the reference refuses: " << o.refusal;
    if (o.reference) {
        EXPECT_EQ(obj_text_difference(*o.fast, *o.reference), "") << path;
    }
    return true;
}

// The two-thread parse (split after the first line end at or after each `step`-th byte) gives
// what the one-thread parse gives, answer or decline; returns how many splits were compared.
std::size_t expect_splits_agree(const fs::path& path, std::size_t step) {
    InputFiles files;
    const InputFile& obj = files.open(path, uint64_t{1} << 30);
    std::string_view text = *obj.bytes;
    if (text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);
    const std::optional<ObjText> whole = parse_obj_fast(text, files, obj, 1000, text.size());
    std::size_t compared = 0;
    for (std::size_t at = 0; at < text.size(); at += step, ++compared) {
        InputFiles split_files;
        const std::optional<ObjText> split =
            parse_obj_fast(text, split_files, split_files.open(path, uint64_t{1} << 30), 1000, at);
        EXPECT_EQ(split.has_value(), whole.has_value()) << path << ": split from byte " << at;
        if (split && whole) {
            EXPECT_EQ(obj_text_difference(*whole, *split), "") << path << ": split from byte " << at;
        }
    }
    return compared;
}

bool has_nul_or_utf16(const fs::path& p) {
    const std::string t = read_text(p);
    return t.find('\0') != std::string::npos || t.rfind("\xFE\xFF", 0) == 0 || t.rfind("\xFF\xFE", 0) == 0;
}

}  // namespace

TEST(ObjParse, EveryRepositoryObjFileAgrees) {
    std::size_t files = 0, answered = 0;
    std::string declined;
    for (const char* dir : {"assets", "tests/data", "fuzz/seeds"})
        for (const auto& e : fs::recursive_directory_iterator(fs::path(LAMBERT_SOURCE_DIR) / dir)) {
            if (!e.is_regular_file() || e.path().extension() != ".obj" || has_nul_or_utf16(e.path())) continue;
            ++files;
            if (expect_agree(e.path())) ++answered;
            else declined += " " + e.path().filename().string();
        }
    EXPECT_GT(files, 30u);
    // The rest have lines, points, vertex colours, crease tags, or numbers and indices broken on
    // purpose (the fuzz regressions, tests/data/bad).
    EXPECT_GE(answered, 20u) << answered << " of " << files << "; declined:" << declined;
    // The models of assets/ that are not about edge cases of the format are all read fast.
    for (const char* model : {"assets/models/spot-obj/spot.obj", "assets/scenes/models/octahedron.obj",
                              "assets/models/obj-edge/cornell_box.obj", "assets/models/obj-edge/cube.obj"})
        EXPECT_TRUE(expect_agree(fs::path(LAMBERT_SOURCE_DIR) / model)) << model;
}

TEST(ObjParse, TheCommonFormsAreReadByTheFastParser) {
    TempDir dir;
    dir.write("m.mtl", "newmtl red\nKd 1 0 0\nnewmtl blue\nKd 0 0 1\n");
    const std::vector<std::string> texts = {
        "v 0.296502 -0.907931 0.450151\nv 1 0 0\nv 0 1 0\nf 1 2 3\n",  // the bunny's form
        "# comment\r\nv 1 2 3\r\nv 4 5 6\r\nv 7 8 -9\r\nvn 0 0 1\r\nf 1//1 2//1 3//1\r\n",
        "v 1 0 0\rv 0 1 0\rv 0 0 1\rf 1 2 3\r",
        "v -.5 +1. 1e3\nv 1E-3 -0.0 3.14159265358979\nv 0.1234567890123 12345678901234567890 7\nf -3 -2 -1 # tail\n",
        "mtllib m.mtl\no  spaced name  \nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvt 1 1\nusemtl red\n"
        "s 1\nf 1/1 2/2 3/1 4/2\nusemtl blue\ns off\nf 1/1/ 2/2/ 3/1/\ng a  b #c\nusemtl nothing\nf 1 3 4\n"
        "g \nf 4 3 1\no\tx\nusemtl red\n",
        "v 1 0 0\nv 0 1 0\nv 0 0 1\nvn 1 0 0\nf 1/1/1 2/2/1 3/3/1\nf 1// 2// 3//\ns 7\nf 3 2 1\n",
    };
    for (std::size_t i = 0; i < texts.size(); ++i) {
        const fs::path p = dir.write("t" + std::to_string(i) + ".obj", texts[i]);
        EXPECT_TRUE(expect_agree(p)) << "text " << i << " was not read by the fast parser:\n" << texts[i];
        expect_splits_agree(p, 1);
    }
}

// The two-thread parse split at every byte of texts made for its edges: a split inside a run of
// faces whose negative indices reach back across it, into v/vt/vn triples, \r\n line ends, a last
// line without a line end, a lone \r before the split (the first part's counts are then off, and
// the tail must be dropped), statements that end the tail (usemtl, s, o, g, mtllib) and lines
// that make either part decline.
TEST(ObjParse, EverySplitGivesTheOneThreadResult) {
    TempDir dir;
    dir.write("m.mtl", "newmtl red\nKd 1 0 0\nnewmtl blue\nKd 0 0 1\n");
    const std::string quad = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n";
    const std::vector<std::string> texts = {
        quad + "f 1 2 3\nf -4 -3 -2\nf -1 -2 -3\nv 2 2 2\nf -1 -2 -3\nf 1 2 -1\nf -5 -4 -1\n",
        "v 1 2 3\r\nv 4 5 6\r\nvt 0 0\r\nvt 1 1\r\nvn 0 0 1\r\nv 7 8 9\r\nf 1/1/1 2/2/1 3/-1/-1\r\n"
        "vt .5 .5\r\nvn 0 1 0\r\nf -1/-1/-1 -2/-2/-2 -3/-3/1\r\nf 1//1 2//-1 3//1\r\n",
        quad + "f 1 2 3\nf 1 3 4\nf -1 -2 -3",  // no line end at the end
        "v 0 0 0\rv 1 0 0\nv 0 1 0\nv 0 0 1\nf -3 -2 -1\nf 1 2 3\nf -1 -4 -2\n",  // a lone \r
        "mtllib m.mtl\n" + quad + "usemtl red\nf 1 2 3\nf -1 -2 -3\ns 1\nf 1 3 4\nusemtl blue\nf 4 3 2\n"
        "o second\nf -1 -2 -3\ns off\ng a b\nf 1 2 4\nv 5 5 5\nusemtl red\nf -1 -2 -3\n",
        quad + "f 1 2 3\nf 2 3 4\nmtllib m.mtl\nusemtl blue\nf -1 -2 -3\n",
        quad + "f 1 2 3\nf 2 3 4\nl 1 2\nf 1 3 4\n",  // the reference's line: either part declines
        quad + "f 1 2 3\nv 1 x 2\nf 1 3 4\n",
        "v 1 x 2\n" + quad + "f 1 2 3\nf 2 3 4\nf 1 3 4\n",
        quad + "f 1 2 3\n\n  # a comment\n\t\nf 2 3 4 # tail\n\nf 1 3 4\n",
    };
    std::size_t compared = 0;
    for (std::size_t i = 0; i < texts.size(); ++i) {
        const fs::path p = dir.write("s" + std::to_string(i) + ".obj", texts[i]);
        compared += expect_splits_agree(p, 1);
        if (i < 6 || i == 9) {
            EXPECT_TRUE(expect_agree(p)) << "text " << i << " was not read by the fast parser";
        }
    }
    EXPECT_GT(compared, 800u);
}

TEST(ObjParse, DeclinesWhatItDoesNotReproduce) {
    TempDir dir;
    const std::string tri = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
    const std::vector<std::string> texts = {
        tri + "l 1 2\nf 1 2 3\n",         tri + "p 1\nf 1 2 3\n",
        "v 1 2 3 0.5 0.5 0.5\n" + tri + "f 1 2 3\n",
        "v 1 nan 2\n" + tri + "f 1 2 3\n", tri + "f 1 2 0\n",
        tri + "f 1e1 2 3\n",              "v 3.4028235e38 0 0\n" + tri + "f 1 2 3\n",
        tri + "f 1 2\n",                  tri + "s\nf 1 2 3\n",
        tri + "o\nf 1 2 3\n",             tri + "f 1 2 99999999999\n",
        tri + "vw 0 0 1\nf 1 2 3\n",      tri + "f 1/2/3/4 2 3\n",
        "v 1e1234567890 0 0\n" + tri + "f 1 2 3\n",
        tri + "o 1e12345678901\nf 1 2 3\n",
    };
    for (std::size_t i = 0; i < texts.size(); ++i) {
        const fs::path p = dir.write("d" + std::to_string(i) + ".obj", texts[i]);
        EXPECT_FALSE(parse_both(p).fast) << "text " << i << ":\n" << texts[i];
    }
}

// Random files in the grammar the fast parser reads, numbers in many spellings (every digit
// count up to 17, leading dots, signs, exponents to 1e±40, more than 7 decimals, which take
// tinyobjloader's pow path), relative and absolute indices in each slot form, objects, groups,
// materials and smoothing groups.
TEST(ObjParse, GeneratedFilesAgree) {
    TempDir dir;
    dir.write("g.mtl", "newmtl a\nKd 1 0 0\nnewmtl b\nKd 0 1 0\n");
    std::mt19937_64 rng(12345);
    auto pick = [&](int n) { return int(rng() % unsigned(n)); };
    auto number = [&]() {
        const double x = std::ldexp(double(rng() % 1000000007) / 1000000007.0 - 0.5, pick(60) - 30);
        char buf[64];
        switch (pick(5)) {
            case 0: std::snprintf(buf, sizeof buf, "%.*g", 1 + pick(17), x); break;
            case 1: std::snprintf(buf, sizeof buf, "%.*e", pick(12), x * std::pow(10.0, pick(20) - 10)); break;
            case 2: std::snprintf(buf, sizeof buf, "%.*f", pick(12), x); break;
            case 3: std::snprintf(buf, sizeof buf, "%d", pick(2000) - 1000); break;
            default: std::snprintf(buf, sizeof buf, "%.6f", x); break;
        }
        std::string s = buf;
        if (s.rfind("0.", 0) == 0 && pick(3) == 0) s.erase(0, 1);  // ".5"
        if (s.rfind("-0.", 0) == 0 && pick(3) == 0) s.erase(1, 1);  // "-.5"
        if (s[0] != '-' && pick(8) == 0) s = "+" + s;
        return s;
    };
    std::size_t answered = 0;
    for (int f = 0; f < 60; ++f) {
        std::ostringstream t;
        int v = 0, vt = 0, vn = 0;
        if (pick(2)) t << "mtllib g.mtl\n";
        for (int l = 0; l < 300; ++l) {
            const int kind = pick(20);
            if (kind < 7 || v < 3) {
                t << "v " << number() << ' ' << number() << ' ' << number() << '\n';
                ++v;
            } else if (kind < 9) {
                t << "vn " << number() << ' ' << number() << ' ' << number() << '\n';
                ++vn;
            } else if (kind < 10) {
                t << "vt " << number() << ' ' << number() << '\n';
                ++vt;
            } else if (kind < 16) {
                const int corners = 3 + (pick(4) == 0 ? pick(6) : 0);
                const int form = pick(4);  // v, v/vt, v//vn, v/vt/vn (each slot only when there is one)
                t << 'f';
                for (int c = 0; c < corners; ++c) {
                    auto index = [&](int n) { return pick(2) ? std::to_string(1 + pick(n)) : std::to_string(-1 - pick(n)); };
                    t << (pick(4) ? " " : "\t") << index(v);
                    if (form == 1 && vt) t << '/' << index(vt);
                    if (form == 2 && vn) t << "//" << index(vn);
                    if (form == 3 && vt && vn) t << '/' << index(vt) << '/' << index(vn);
                    if (form == 0 && pick(6) == 0) t << "//";
                }
                t << (pick(8) == 0 ? " # c\n" : "\n");
            } else if (kind == 16) {
                t << (pick(2) ? "o obj " : "g grp ") << pick(5) << (pick(3) ? "" : "  ") << '\n';
            } else if (kind == 17) {
                t << "usemtl " << (pick(3) == 0 ? "none" : pick(2) ? "a" : "b") << '\n';
            } else if (kind == 18) {
                t << "s " << (pick(3) == 0 ? "off" : std::to_string(pick(4))) << '\n';
            } else {
                t << "# " << number() << '\n';
            }
        }
        const fs::path p = dir.write("gen" + std::to_string(f) + ".obj", t.str());
        if (expect_agree(p)) ++answered;
        expect_splits_agree(p, t.str().size() / 7 + 1);
    }
    EXPECT_GT(answered, 50u);
}

// The importer's vertex dedup (a first-use table per file vertex, a map per mesh for the rest):
// the same file vertex used by faces of two materials, and with two normals in one material,
// gives each mesh its own vertices, every corner the position and normal its face names.
TEST(ObjParse, SharedVerticesStayApartPerMaterialAndNormal) {
    TempDir dir;
    dir.write("m.mtl", "newmtl a\nKd 1 0 0\nnewmtl b\nKd 0 1 0\n");
    const fs::path p = dir.write("shared.obj",
                                 "mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvn 0 0 1\nvn 0 0 -1\n"
                                 "usemtl a\nf 1//1 2//1 3//1\nf 1//2 3//2 2//2\nusemtl b\nf 1//1 3//1 4//1\n");
    const Scene s = load(p);
    ASSERT_EQ(s.meshes.size(), 2u);
    const glm::vec3 v[4] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
    const uint32_t corners[2][6] = {{0, 1, 2, 0, 2, 1}, {0, 2, 3, 0, 0, 0}};
    const float nz[2][2] = {{1, -1}, {1, 1}};
    for (std::size_t m = 0; m < 2; ++m) {
        const Mesh& mesh = s.meshes[m];
        ASSERT_EQ(mesh.indices.size(), m == 0 ? 6u : 3u);
        EXPECT_EQ(mesh.positions.size(), m == 0 ? 6u : 3u) << "mesh " << m;  // (vertex, normal) pairs of its own
        for (std::size_t k = 0; k < mesh.indices.size(); ++k) {
            const uint32_t i = mesh.indices[k];
            ASSERT_LT(i, mesh.positions.size());
            EXPECT_EQ(mesh.positions[i], v[corners[m][k]]) << "mesh " << m << " corner " << k;
            EXPECT_EQ(mesh.normals[i], glm::vec3(0, 0, nz[m][k / 3])) << "mesh " << m << " corner " << k;
        }
    }
}

// Large shapes of flat triangles in one untextured material are built on two threads (the
// normals beside the positions and indices): the mesh is the one-thread builder's, vertex for
// vertex, and so is the error for an index out of range. The one-thread builder is made to run on
// the same faces by a `vn` line that no face uses (a file with normals is not all flat).
TEST(ObjParse, FlatTrianglesOnTwoThreadsAreTheOneThreadMesh) {
    TempDir dir;
    std::mt19937 rng(7);
    std::ostringstream v, f;
    const int vertices = 3000, faces = 20000;  // over the two-thread threshold (2^14 faces)
    for (int i = 0; i < vertices; ++i)
        v << "v " << int(rng() % 2001) - 1000 << '.' << rng() % 1000 << ' ' << int(rng() % 201) - 100 << ' '
          << (rng() % 7 == 0 ? 0 : int(rng() % 50)) << '\n';
    for (int i = 0; i < faces; ++i) {
        const int a = 1 + int(rng() % vertices), b = 1 + int(rng() % vertices);
        const int c = rng() % 50 == 0 ? a : 1 + int(rng() % vertices);  // some degenerate
        f << "f " << a << ' ' << (rng() % 3 == 0 ? -1 - int(rng() % vertices) : b) << ' ' << c << '\n';
    }
    for (const bool bad : {false, true}) {
        const std::string faces_text = bad ? f.str() + "f 1 2 " + std::to_string(vertices + 1) + "\n" : f.str();
        for (const std::string extra : {"", "s 1\n"}) {  // `s 1` with --flat-normals: flat all the same
            ImportOptions o;
            o.obj_flat_normals = !extra.empty();
            const fs::path two = dir.write("two.obj", v.str() + extra + faces_text);
            const fs::path one = dir.write("one.obj", v.str() + "vn 0 0 1\n" + extra + faces_text);
            if (bad) {
                std::string e1, e2;
                try { load(two, {}, o); } catch (const InputError& e) { e1 = e.what(); }
                try { load(one, {}, o); } catch (const InputError& e) { e2 = e.what(); }
                EXPECT_NE(e1.find("face 20001: vertex index 3001 is out of range"), std::string::npos) << e1;
                EXPECT_EQ(e1.substr(e1.find(": ")), e2.substr(e2.find(": ")));  // past the file name
                continue;
            }
            const Scene a = load(two, {}, o), b = load(one, {}, o);
            ASSERT_EQ(a.meshes.size(), 1u);
            ASSERT_EQ(b.meshes.size(), 1u);
            const Mesh &x = a.meshes[0], &y = b.meshes[0];
            ASSERT_GT(x.indices.size(), 3u * 19000);
            expect_same_mesh(x, y);
        }
    }
}
