// OBJ/MTL texture maps at import (scene/obj_textures.hpp, scene/mtl_maps.hpp): the draw's texture,
// its image's texels, the texture coordinates (OBJ's v flipped to the image's rows, the -o/-s
// options), the sampler of -clamp, Kd and Ka with a map, and every refusal and warning naming the
// .mtl file and line. CPU only.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "scene/input_error.hpp"
#include "support/import_util.hpp"

using namespace lambert;
using namespace lambert::test;

namespace {

const uint8_t kTexels[3][4][3] = {
    {{255, 10, 128}, {40, 200, 90}, {128, 128, 128}, {230, 60, 20}},
    {{0, 90, 255}, {180, 250, 5}, {70, 30, 160}, {255, 255, 255}},
    {{100, 0, 60}, {20, 140, 220}, {210, 170, 40}, {60, 60, 250}},
};

// An .mtl colour as tinyobjloader stores it (float).
glm::dvec3 f3(float r, float g, float b) { return {r, g, b}; }

fs::path data(const std::string& name) { return fs::path(LAMBERT_SOURCE_DIR) / "tests/data/obj-textures" / name; }

// quad.obj (vt (0.1, 0.2) (0.9, 0.2) (0.9, 0.7) (0.1, 0.7) at the corners, v up) using material
// m of quad.mtl, whose text after "newmtl m" is `mtl` (so its first map line is line 2 or later).
fs::path write_quad(const TempDir& dir, const std::string& mtl, bool vt = true) {
    dir.write("texels.png", read_text(data("texels.png")));
    dir.write("quad.mtl", "newmtl m\n" + mtl);
    return dir.write("quad.obj", std::string("mtllib quad.mtl\nv -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\n") +
                                     "vt 0.1 0.2\nvt 0.9 0.2\nvt 0.9 0.7\nvt 0.1 0.7\nusemtl m\n" +
                                     (vt ? "f 1/1 2/2 3/3 4/4\n" : "f 1 2 3 4\n"));
}

bool has_warning(const Scene& s, const std::string& part) {
    for (const std::string& w : s.warnings)
        if (w.find(part) != std::string::npos) return true;
    return false;
}

std::string refusal(const fs::path& p) {
    try {
        load(p);
    } catch (const InputError& e) {
        return e.what();
    }
    return "(imported)";
}

// The uv the importer must give the corner at position (x, y) under uv' = uv * s + o, v flipped.
glm::vec2 expected_uv(const glm::vec3& p, double su = 1, double sv = 1, double ou = 0, double ov = 0) {
    const double u = p.x < 0 ? 0.1 : 0.9, v = p.y < 0 ? 0.2 : 0.7;
    return {float(u * su + ou), float(1.0 - (v * sv + ov))};
}

}  // namespace

TEST(ObjTextureMaps, MapKdGivesTheTexelsAndCoordinatesWithVFlipped) {
    TempDir dir;
    const Scene s = load(write_quad(dir, "Kd 0.9 0.8 0.7\nmap_Kd texels.png\n"));
    EXPECT_TRUE(s.warnings.empty());
    ASSERT_EQ(s.draws.size(), 1u);
    const Draw& d = s.draws[0];
    ASSERT_EQ(d.base_texture, 0);
    ASSERT_EQ(s.textures.size(), 1u);
    EXPECT_EQ(s.textures[0].sampler, TextureSampler{});  // MTL has no sampler: lambert's default
    const RgbaImage& img = *s.images.at(s.textures[0].image).pixels;
    ASSERT_EQ(img.width, 4u);
    ASSERT_EQ(img.height, 3u);
    for (uint32_t y = 0; y < 3; ++y)
        for (uint32_t x = 0; x < 4; ++x)
            for (int c = 0; c < 3; ++c) EXPECT_EQ(img.pixel(x, y)[c], kTexels[y][x][c]) << x << "," << y;
    EXPECT_EQ(d.material.diffuse, f3(0.9f, 0.8f, 0.7f));
    EXPECT_EQ(d.material.ambient, d.material.diffuse);  // Ka absent: follows Kd, texture included
    EXPECT_TRUE(d.texture_tints_ambient);
    const Mesh& m = s.meshes[d.mesh];
    ASSERT_EQ(m.uvs.size(), m.positions.size());
    for (std::size_t i = 0; i < m.positions.size(); ++i) {
        EXPECT_FLOAT_EQ(m.uvs[i].x, expected_uv(m.positions[i]).x);
        EXPECT_FLOAT_EQ(m.uvs[i].y, expected_uv(m.positions[i]).y);  // the top corners (v 0.7) near row 0
    }
}

TEST(ObjTextureMaps, OffsetScaleAndClampOptions) {
    TempDir dir;
    const Scene s = load(write_quad(dir, "Kd 1 1 1\nmap_Kd -o 0.25 0.5 -s 2 3 1 -clamp on texels.png\n"));
    EXPECT_TRUE(s.warnings.empty()) << s.warnings.front();
    ASSERT_EQ(s.draws.at(0).base_texture, 0);
    EXPECT_EQ(s.textures[0].sampler.wrap_u, TextureWrap::ClampToEdge);
    EXPECT_EQ(s.textures[0].sampler.wrap_v, TextureWrap::ClampToEdge);
    const Mesh& m = s.meshes[s.draws[0].mesh];
    for (std::size_t i = 0; i < m.positions.size(); ++i) {
        const glm::vec2 want = expected_uv(m.positions[i], 2, 3, 0.25, 0.5);
        EXPECT_FLOAT_EQ(m.uvs[i].x, want.x);
        EXPECT_FLOAT_EQ(m.uvs[i].y, want.y);
    }
}

TEST(ObjTextureMaps, UnsupportedAndMalformedOptionsAreLeftOutWithTheirLine) {
    TempDir dir;
    const Scene s = load(write_quad(dir, "Kd 1 1 1\n\nmap_Kd -mm 0 1 -bm 2 -blendu off -o texels.png\n"));
    ASSERT_EQ(s.draws.at(0).base_texture, 0);  // drawn, without them
    EXPECT_TRUE(has_warning(s, "quad.mtl: line 4: map_Kd: option -mm is not supported"));
    EXPECT_TRUE(has_warning(s, "quad.mtl: line 4: map_Kd: option -bm is not supported"));
    EXPECT_TRUE(has_warning(s, "quad.mtl: line 4: map_Kd: option -blendu is not supported"));
    EXPECT_TRUE(has_warning(s, "quad.mtl: line 4: map_Kd: option -o needs 1 to 3 finite numbers"));
    EXPECT_EQ(s.warnings.size(), 4u);
}

TEST(ObjTextureMaps, FileNamesWithSpacesAndSubfolders) {
    TempDir dir;
    dir.write("tex els.png", read_text(data("tex els.png")));
    const Scene s = load(write_quad(dir, "map_Kd tex els.png   \n"));
    ASSERT_EQ(s.draws.at(0).base_texture, 0);
    EXPECT_NE(s.images[0].name.find("tex els.png"), std::string::npos);
    EXPECT_EQ(s.draws[0].material.diffuse, glm::dvec3(1.0));  // no Kd with a map: the texels are the colour
}

TEST(ObjTextureMaps, KaWithAndWithoutItsOwnMap) {
    {
        TempDir dir;
        const Scene s = load(write_quad(dir, "Ka 0.2 0.3 0.4\nKd 0.9 0.8 0.7\nmap_Kd texels.png\n"));
        EXPECT_EQ(s.draws.at(0).material.ambient, f3(0.2f, 0.3f, 0.4f));
        EXPECT_FALSE(s.draws[0].texture_tints_ambient);  // Ka of its own, no map_Ka: untextured
        EXPECT_TRUE(s.warnings.empty());
    }
    {
        TempDir dir;
        const Scene s = load(write_quad(dir, "Ka 0.2 0.3 0.4\nKd 0.9 0.8 0.7\nmap_Ka texels.png\nmap_Kd texels.png\n"));
        EXPECT_TRUE(s.draws.at(0).texture_tints_ambient);  // map_Ka is map_Kd: Ka x texel
        EXPECT_TRUE(s.warnings.empty());
    }
    {
        // Another image: the ambient colour's own texture (Ka x its texel), the base texture's
        // coordinates.
        TempDir dir;
        dir.write("other.png", read_text(data("texels.png")));  // another file: another image
        const Scene s = load(write_quad(dir, "Ka 0.2 0.3 0.4\nmap_Ka other.png\nmap_Kd texels.png\n"));
        EXPECT_FALSE(s.draws.at(0).texture_tints_ambient);
        ASSERT_GE(s.draws[0].ambient_texture, 0);
        EXPECT_EQ(s.images.size(), 2u);
        EXPECT_NE(s.textures[std::size_t(s.draws[0].ambient_texture)].image, s.textures[std::size_t(s.draws[0].base_texture)].image);
        EXPECT_EQ(s.draws[0].material.ambient, f3(0.2f, 0.3f, 0.4f));
        EXPECT_TRUE(s.warnings.empty());
    }
    {
        // The same image with other -o/-s: one set of coordinates, so map_Ka is left out.
        TempDir dir;
        const Scene s = load(write_quad(dir, "Ka 0.2 0.3 0.4\nmap_Ka -o 0.5 texels.png\nmap_Kd texels.png\n"));
        EXPECT_FALSE(s.draws.at(0).texture_tints_ambient);
        EXPECT_EQ(s.draws[0].ambient_texture, -1);
        EXPECT_TRUE(has_warning(s, "quad.mtl: line 3: map_Ka has other -o/-s options than map_Kd"));
    }
}

TEST(ObjTextureMaps, MapKeAndMapKsAreTheEmissionAndSpecularTextures) {
    {
        TempDir dir;
        const Scene s = load(write_quad(dir, "Kd 1 1 1\nKs 0.5 0.5 0.5\nillum 2\nKe 0.4 0.3 0.2\nmap_Ks texels.png\nmap_Ke -clamp on texels.png\n"));
        const Draw& d = s.draws.at(0);
        EXPECT_EQ(d.base_texture, -1);
        ASSERT_GE(d.emission_texture, 0);
        ASSERT_GE(d.specular_texture, 0);
        EXPECT_EQ(s.images.size(), 1u);  // one image, two samplers (-clamp)
        EXPECT_EQ(s.textures[std::size_t(d.emission_texture)].sampler.wrap_u, TextureWrap::ClampToEdge);
        EXPECT_EQ(s.textures[std::size_t(d.specular_texture)].sampler.wrap_u, TextureWrap::Repeat);
        EXPECT_EQ(d.material.emission, f3(0.4f, 0.3f, 0.2f));
        EXPECT_EQ(d.material.diffuse, glm::dvec3(1.0));
        ASSERT_EQ(s.meshes[0].uvs.size(), s.meshes[0].positions.size());  // the maps' coordinates, v flipped
        for (std::size_t i = 0; i < s.meshes[0].uvs.size(); ++i) EXPECT_EQ(s.meshes[0].uvs[i], expected_uv(s.meshes[0].positions[i]));
        EXPECT_TRUE(s.warnings.empty());
    }
    {
        // Without map_Kd the first map drawn (map_Ke) gives the coordinates' options; map_Ks with
        // others is left out with a warning naming it.
        TempDir dir;
        const Scene s = load(write_quad(dir, "Ks 0.5 0.5 0.5\nillum 2\nKe 1 1 1\nmap_Ke -s 2 2 texels.png\nmap_Ks texels.png\n"));
        EXPECT_GE(s.draws.at(0).emission_texture, 0);
        EXPECT_EQ(s.draws[0].specular_texture, -1);
        ASSERT_EQ(s.meshes[0].uvs.size(), s.meshes[0].positions.size());
        for (std::size_t i = 0; i < s.meshes[0].uvs.size(); ++i) {
            const glm::vec2 want = expected_uv(s.meshes[0].positions[i], 2, 2);
            EXPECT_NEAR(s.meshes[0].uvs[i].x, want.x, 1e-6);
            EXPECT_NEAR(s.meshes[0].uvs[i].y, want.y, 1e-6);
        }
        EXPECT_TRUE(has_warning(s, "quad.mtl: line 6: map_Ks has other -o/-s options than map_Ke"));
    }
    {
        // A missing map_Ke: a warning as for map_Kd, the emission untextured, no coordinates.
        TempDir dir;
        const Scene s = load(write_quad(dir, "Ke 1 1 1\nmap_Ke nowhere.png\n"));
        EXPECT_EQ(s.draws.at(0).emission_texture, -1);
        EXPECT_TRUE(s.meshes[0].uvs.empty());
        EXPECT_TRUE(has_warning(s, "quad.mtl: line 3: map_Ke 'nowhere.png' names no file; the emission is drawn untextured"));
    }
    {
        // map_Ke without Ke and map_Ks without illum 2: each map multiplies a black colour, draws
        // nothing, and says so (once per material).
        TempDir dir;
        const Scene s = load(write_quad(dir, "Kd 1 1 1\nKs 1 1 1\nmap_Ke texels.png\nmap_Ks texels.png\n"));
        EXPECT_EQ(s.draws.at(0).material.emission, glm::dvec3(0.0));
        EXPECT_TRUE(has_warning(s, "quad.mtl: line 4: map_Ke multiplies Ke, which is 0 0 0 (an absent Ke reads as 0 0 0): the map draws nothing"));
        EXPECT_TRUE(has_warning(s, "quad.mtl: line 5: map_Ks multiplies Ks, which is 0 0 0 or not drawn (illum below 2)"));
        EXPECT_EQ(s.warnings.size(), 2u);
    }
    {
        // The same maps under live colours: no warning.
        TempDir dir;
        const Scene s = load(write_quad(dir, "Kd 1 1 1\nKs 1 1 1\nillum 2\nKe 0.5 0.5 0.5\nmap_Ke texels.png\nmap_Ks texels.png\n"));
        EXPECT_TRUE(s.warnings.empty());
    }
}

TEST(ObjTextureMaps, MissingMapsAndFacesWithoutVtAreDrawnUntexturedWithAWarning) {
    {
        TempDir dir;
        const Scene s = load(write_quad(dir, "Kd 0.9 0.8 0.7\nmap_Kd nowhere.png\n"));
        EXPECT_EQ(s.draws.at(0).base_texture, -1);
        EXPECT_TRUE(s.meshes[0].uvs.empty());
        EXPECT_EQ(s.draws[0].material.diffuse, f3(0.9f, 0.8f, 0.7f));
        ASSERT_EQ(s.warnings.size(), 1u);
        EXPECT_NE(s.warnings[0].find("quad.mtl: line 3: map_Kd 'nowhere.png' names no file; drawn untextured"), std::string::npos)
            << s.warnings[0];
    }
    {
        TempDir dir;
        const Scene s = load(write_quad(dir, "Kd 0.9 0.8 0.7\nmap_Kd texels.png\n", false));
        EXPECT_EQ(s.draws.at(0).base_texture, -1);
        EXPECT_TRUE(s.meshes[0].uvs.empty());
        EXPECT_TRUE(has_warning(s, "face 1 has no texture coordinates (vt)"));
    }
    {
        TempDir dir;
        dir.write("notes.txt", "not an image");
        const Scene s = load(write_quad(dir, "map_Kd notes.txt\n"));
        EXPECT_EQ(s.draws.at(0).base_texture, -1);
        EXPECT_TRUE(has_warning(s, "is neither a PNG nor a JPEG image"));
        // Untextured: what a map_Kd without Kd gave before, tinyobjloader's 0.6 grey.
        EXPECT_EQ(s.draws[0].material.diffuse, f3(0.6f, 0.6f, 0.6f));
    }
}

TEST(ObjTextureMaps, MapsOutsideTheFolderAndCorruptImagesAreRefused) {
    TempDir dir;
    dir.write("outside.png", read_text(data("texels.png")));
    fs::create_directories(dir.write("x", "").parent_path() / "model");
    const fs::path root = dir.write("x", "").parent_path();
    const auto quad_in_model = [&](const std::string& mtl) {
        std::ofstream(root / "model/quad.mtl") << "newmtl m\n" << mtl;
        std::ofstream(root / "model/quad.obj") << "mtllib quad.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\nusemtl m\nf 1/1 2/2 3/3\n";
        return root / "model/quad.obj";
    };
    std::string e = refusal(quad_in_model("map_Kd ../outside.png\n"));
    EXPECT_NE(e.find("quad.obj"), std::string::npos) << e;
    EXPECT_NE(e.find("outside the folder"), std::string::npos) << e;
    e = refusal(quad_in_model("map_Kd " + (root / "outside.png").string() + "\n"));
    EXPECT_NE(e.find("outside the folder"), std::string::npos) << e;
    fs::create_symlink(root / "outside.png", root / "model/link.png");
    e = refusal(quad_in_model("map_Kd link.png\n"));
    EXPECT_NE(e.find("outside the folder"), std::string::npos) << e;
    const std::string png = read_text(data("texels.png"));
    std::ofstream(root / "model/cut.png", std::ios::binary) << png.substr(0, png.size() - 30);
    e = refusal(quad_in_model("Kd 1 1 1\nmap_Kd cut.png\n"));
    EXPECT_NE(e.find("cut.png"), std::string::npos) << e;
    EXPECT_NE(e.find("quad.mtl: line 3: map_Kd"), std::string::npos) << e;
    // The same confinement and decoding for the other maps.
    for (const char* key : {"map_Ke", "map_Ks", "map_Ka"}) {
        SCOPED_TRACE(key);
        e = refusal(quad_in_model("Ka 1 1 1\nKs 1 1 1\nillum 2\nKe 1 1 1\n" + std::string(key) + " ../outside.png\n"));
        EXPECT_NE(e.find("line 6 " + std::string(key)), std::string::npos) << e;
        EXPECT_NE(e.find("outside the folder"), std::string::npos) << e;
        e = refusal(quad_in_model("Ka 1 1 1\nKs 1 1 1\nillum 2\nKe 1 1 1\n" + std::string(key) + " cut.png\n"));
        EXPECT_NE(e.find("cut.png"), std::string::npos) << e;
        EXPECT_NE(e.find("quad.mtl: line 6: " + std::string(key)), std::string::npos) << e;
    }
}

TEST(ObjTextureMaps, OneImageForTwoMaterialsAndNoneForUnusedOnes) {
    TempDir dir;
    dir.write("texels.png", read_text(data("texels.png")));
    dir.write("two.mtl", "newmtl a\nmap_Kd texels.png\nnewmtl b\nKd 0.5 0.5 0.5\nmap_Kd ./texels.png\nnewmtl unused\nmap_Kd nowhere.png\n");
    const Scene s = load(dir.write("two.obj", "mtllib two.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\n"
                                              "usemtl a\nf 1/1 2/2 3/3\nusemtl b\nf 1/1 3/3 2/2\n"));
    ASSERT_EQ(s.draws.size(), 2u);
    EXPECT_EQ(s.images.size(), 1u);
    EXPECT_EQ(s.draws[0].base_texture, 0);
    EXPECT_EQ(s.draws[1].base_texture, 0);
    EXPECT_TRUE(s.warnings.empty());  // the unused material's missing map is not looked at
}

TEST(ObjTextureMaps, WithoutMapsAnObjWithVtHasNoCoordinates) {
    TempDir dir;
    const Scene s = load(write_quad(dir, "Kd 0.9 0.8 0.7\n"));
    EXPECT_TRUE(s.meshes.at(0).uvs.empty());
    EXPECT_EQ(s.draws[0].base_texture, -1);
    EXPECT_TRUE(s.textures.empty());
}
