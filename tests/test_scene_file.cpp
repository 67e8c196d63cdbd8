// Scene files: the JSON format drives the ModelStack exactly like code does, and every
// malformed file is refused with the file, the JSON path and the reason.
#include <array>
#include <filesystem>
#include <fstream>
#include <functional>
#include <set>
#include <string>

#include <unistd.h>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "render/variant.hpp"
#include "scene/bounds.hpp"
#include "scene/default_scene.hpp"
#include "scene/draw_list.hpp"
#include "scene/input_error.hpp"
#include "scene/scene_file.hpp"
#include "scene/scene_source.hpp"
#include "support/import_util.hpp"

namespace lambert {
namespace {

const std::filesystem::path kScenes = std::filesystem::path(LAMBERT_SOURCE_DIR) / "assets" / "scenes";
const std::filesystem::path kBad = std::filesystem::path(LAMBERT_SOURCE_DIR) / "tests" / "data" / "bad_scenes";

double max_abs_diff(const glm::dmat4& a, const glm::dmat4& b) {
    double m = 0;
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) m = std::max(m, std::abs(a[c][r] - b[c][r]));
    return m;
}

TEST(SceneFile, LectureSceneEqualsTheBuiltInSceneBuiltInCode) {
    const Scene file = load_scene_file(kScenes / "lecture.json", {});
    const Scene code = make_default_scene();
    ASSERT_EQ(file.draws.size(), code.draws.size());
    for (std::size_t i = 0; i < code.draws.size(); ++i) {
        EXPECT_LE(max_abs_diff(file.draws[i].model, code.draws[i].model), 1e-15) << "draw " << i;
        EXPECT_EQ(file.draws[i].material, code.draws[i].material) << "draw " << i;
        EXPECT_EQ(file.meshes[file.draws[i].mesh].indices, code.meshes[code.draws[i].mesh].indices) << "draw " << i;
    }
    EXPECT_EQ(file.meshes.size(), 2u) << "the same procedural mesh is shared, not duplicated";
    EXPECT_EQ(file.camera.eye, code.camera.eye);
    EXPECT_EQ(file.lighting.ambient, code.lighting.ambient);
    ASSERT_EQ(file.lighting.lights.size(), 1u);
    EXPECT_EQ(file.lighting.lights[0].direction, code.lighting.lights[0].direction);
}

TEST(SceneFile, GroupsInstanceTheirNodesUnderEachUse) {
    const Scene s = load_scene_file(kScenes / "shapes.json", {});
    // floor + 2 pillars x 2 nodes + torus + ellipsoid
    ASSERT_EQ(s.draws.size(), 7u);
    EXPECT_EQ(s.draws[1].mesh, s.draws[3].mesh);
    EXPECT_NEAR(s.draws[3].model[3].x - s.draws[1].model[3].x, 4.4, 1e-12);
    const DrawList list = prepare_draws(s);
    EXPECT_TRUE(list.features.mirrored);
    EXPECT_EQ(choose_variant(list).variant, Variant::Full);
}

TEST(SceneFile, FitCameraSeesTheWholeScene) {
    const Scene s = load_scene_file(kScenes / "shapes.json", SceneFileOptions{{}, 16.0 / 9.0});
    const auto b = world_bounds(s);
    ASSERT_TRUE(b.has_value());
    const glm::dmat4 vp = projection(s.camera, 16.0 / 9.0) * view_rotation(s.camera);
    for (int corner = 0; corner < 8; ++corner) {
        const glm::dvec3 c((corner & 1) ? b->hi.x : b->lo.x, (corner & 2) ? b->hi.y : b->lo.y, (corner & 4) ? b->hi.z : b->lo.z);
        const glm::dvec4 clip = vp * glm::dvec4(c - s.camera.eye, 1.0);
        ASSERT_GT(clip.w, 0.0);
        EXPECT_LE(std::abs(clip.x / clip.w), 1.0);
        EXPECT_LE(std::abs(clip.y / clip.w), 1.0);
        EXPECT_GE(clip.z / clip.w, 0.0);
        EXPECT_LE(clip.z / clip.w, 1.0);
    }
}

TEST(SceneFile, NoLightsMeansTheAmbientVariant) {
    const Scene s = load_scene_file(kScenes / "ambient-only.json", {});
    EXPECT_TRUE(s.lighting.lights.empty());
    EXPECT_EQ(choose_variant(prepare_draws(s)).variant, Variant::Ambient);
}

struct BadCase {
    const char* file;
    const char* expect;  // a fragment of the message, besides the file name
};

class BadSceneFile : public ::testing::TestWithParam<BadCase> {};

TEST_P(BadSceneFile, IsRefusedWithFilePathAndReason) {
    const BadCase c = GetParam();
    const auto path = kBad / c.file;
    try {
        load_scene(path.string(), {});  // the entry point of every source: load, then validate
        FAIL() << c.file << " was accepted";
    } catch (const InputError& e) {
        const std::string msg = e.what();
        EXPECT_NE(msg.find(path.string()), std::string::npos) << msg;
        EXPECT_NE(msg.find(c.expect), std::string::npos) << "expected '" << c.expect << "' in: " << msg;
    }
}

INSTANTIATE_TEST_SUITE_P(
    Corpus, BadSceneFile,
    ::testing::Values(BadCase{"syntax.json", "not valid JSON"}, BadCase{"unknown-key.json", "nodes[0]: unknown key \"colour\""},
                      BadCase{"wrong-type.json", "nodes[0].color: must be an array of 3 numbers"},
                      BadCase{"infinite-number.json", "number overflow"}, BadCase{"nan-literal.json", "not valid JSON"},
                      BadCase{"zero-segments.json", "nodes[0].mesh.segments: must be an integer in [3, 4096], got 0"},
                      BadCase{"negative-segments.json", "got -4"}, BadCase{"bad-torus.json", "minor < major"},
                      BadCase{"missing-material.json", "no material named \"nope\""},
                      BadCase{"cyclic-group.json", "contains itself"}, BadCase{"missing-group.json", "no group named"},
                      BadCase{"missing-mesh-file.json", "no such file"}, BadCase{"empty.json", "draws nothing"},
                      BadCase{"no-mesh.json", "draws nothing"}, BadCase{"no-nodes.json", "missing required key \"nodes\""},
                      BadCase{"not-an-object.json", "must be an object"}, BadCase{"unknown-mesh.json", "unknown mesh type"},
                      BadCase{"unknown-transform.json", "unknown transform \"spin\""},
                      BadCase{"zero-axis.json", "axis: must not be the zero vector"},
                      BadCase{"short-matrix.json", "16 numbers"}, BadCase{"projective-matrix.json", "must be affine"},
                      BadCase{"zero-light.json", "lights[0].direction: must not be the zero vector"},
                      BadCase{"negative-diffuse.json", "lights[0].diffuse[0]: must be in"},
                      BadCase{"camera-degenerate.json", "must differ from eye"},
                      BadCase{"near-beyond-far.json", "must be greater than near"},
                      BadCase{"zero-fov.json", "camera.fov_y: must be in"},
                      BadCase{"colour-out-of-range.json", "nodes[0].color[0]: must be in [0.0, 1.0]"},
                      BadCase{"future-version.json", "lambert: format version 7 is newer than this lambert reads (version 1)"},
                      BadCase{"overflow.json", "non-finite"}, BadCase{"zero-bytes.json", "not valid JSON"},
                      BadCase{"too-deep.json", "nested deeper than 256"},
                      BadCase{"too-many-lights.json", "lights: the scene has 257 lights; at most 256 are supported"},
                      BadCase{"light-key-of-other-type.json",
                              "lights[0].position: does not apply to a directional light (only point and spot lights have it)"},
                      BadCase{"spot-cutoff-out-of-range.json",
                              "lights[0].spot_cutoff: must be in [0, 90] (degrees) or exactly 180 (no cone), got 120"},
                      BadCase{"negative-shininess.json", "materials.shiny.shininess: must be >= 0, got -4"}),
    [](const ::testing::TestParamInfo<BadCase>& param) {
        std::string n = param.param.file;
        for (char& ch : n)
            if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
        return n;
    });

TEST(BadSceneFile, EveryFileInTheFolderIsCovered) {
    std::size_t n = 0;
    for (const auto& e : std::filesystem::directory_iterator(kBad)) n += e.path().extension() == ".json";
    EXPECT_EQ(n, 35u) << "add new bad scene files to the table above";
}


// ---- the lighting model's inputs: lights, materials, specular model, viewer ----

// A scene of one cube with `extra` spliced in at the top level ("lights": ..., "materials": ...).
std::string with(const std::string& extra, const std::string& node = R"({"mesh": "cube"})") {
    return R"({"nodes": [)" + node + "]" + (extra.empty() ? "" : ", " + extra) + "}";
}

Scene load_text(const test::TempDir& dir, const std::string& text, const std::string& name = "scene.json") {
    return load_scene_file(dir.write(name, text), {});
}

// Reverse-Z depth: without "far" there is no far plane; without "near" the near plane is as far
// out as the bounds allow (the cube spans z in [-1, 1], so its nearest corner is 4 from the eye).
// A mesh file's "flat_normals" and "smooth_angle": the fold of two triangles meeting at 54.7
// degrees (tests/test_import_obj.cpp) is split or smoothed per node, one import per rule.
TEST(SceneFile, ObjNormalKeysOfAMeshFile) {
    test::TempDir dir;
    dir.write("fold.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 1\nf 1 2 3\nf 2 4 3\n");
    const auto normals_at_corner = [&](const std::string& mesh) {
        const Scene s = load_text(dir, with("", R"({"mesh": {"file": "fold.obj")" + mesh + "}}"));
        std::set<std::array<float, 3>> out;  // the distinct normals at (1, 0, 0)
        const Mesh& m = s.meshes.at(0);
        for (std::size_t v = 0; v < m.positions.size(); ++v)
            if (m.positions[v] == glm::vec3(1, 0, 0)) out.insert({m.normals[v].x, m.normals[v].y, m.normals[v].z});
        return out.size();
    };
    EXPECT_EQ(normals_at_corner(""), 2u);                              // no `s`: flat, two normals there
    EXPECT_EQ(normals_at_corner(R"(, "smooth_angle": 60)"), 1u);       // smoothed across the fold
    EXPECT_EQ(normals_at_corner(R"(, "smooth_angle": 50)"), 2u);       // a hard edge
    EXPECT_EQ(normals_at_corner(R"(, "flat_normals": false)"), 2u);
    try {
        load_text(dir, with("", R"({"mesh": {"file": "fold.obj", "flat_normals": true, "smooth_angle": 60}})"));
        ADD_FAILURE() << "flat_normals with smooth_angle accepted";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("nodes[0].mesh.smooth_angle: cannot be combined with \"flat_normals\": true"),
                  std::string::npos) << e.what();
    }
    EXPECT_THROW(load_text(dir, with("", R"({"mesh": {"file": "fold.obj", "smooth_angle": 200}})")), InputError);
}

TEST(SceneFile, NearAloneOrNeitherGivesAnInfiniteFarPlane) {
    test::TempDir dir;
    const std::string cam = R"("camera": {"eye": [0, 0, 5], "target": [0, 0, 0])";
    const Scene neither = load_text(dir, with(cam + "}"));
    EXPECT_TRUE(std::isinf(neither.camera.z_far));
    EXPECT_DOUBLE_EQ(neither.camera.z_near, 0.99 * 4.0);
    const Scene near_only = load_text(dir, with(cam + R"(, "near": 0.5})"));
    EXPECT_EQ(near_only.camera.z_near, 0.5);
    EXPECT_TRUE(std::isinf(near_only.camera.z_far));
    const Scene both = load_text(dir, with(cam + R"(, "near": 0.5, "far": 7})"));
    EXPECT_EQ(both.camera.z_far, 7.0);
    EXPECT_THROW(load_text(dir, with(cam + R"(, "far": 7})")), InputError);
    const Scene fit = load_scene_file(kScenes / "shapes.json", SceneFileOptions{{}, 16.0 / 9.0});
    EXPECT_TRUE(std::isinf(fit.camera.z_far));
}

TEST(SceneFile, DirectionalLightDefaults) {
    test::TempDir dir;
    const Scene s = load_text(dir, with(R"("lights": [{"direction": [0, 2, 0]}, {"type": "directional", "direction": [1, 0, 0], "diffuse": [0.5, 0.25, 2]}])"));
    ASSERT_EQ(s.lighting.lights.size(), 2u);
    const Light& a = s.lighting.lights[0];
    EXPECT_EQ(a.type, LightType::Directional);
    EXPECT_EQ(a.direction, glm::dvec3(0, 2, 0));  // normalized where it is used
    EXPECT_EQ(a.diffuse, glm::dvec3(1.0));
    EXPECT_EQ(a.specular, glm::dvec3(1.0));
    EXPECT_EQ(a.ambient, glm::dvec3(0.0));
    const Light& b = s.lighting.lights[1];
    EXPECT_EQ(b.type, LightType::Directional);
    EXPECT_EQ(b.diffuse, glm::dvec3(0.5, 0.25, 2));
    EXPECT_EQ(b.specular, b.diffuse) << "specular defaults to the light's diffuse";
    // The old form gives exactly the light the old loader made (with specular = diffuse).
    EXPECT_EQ(b, Light::directional(glm::dvec3(1, 0, 0), glm::dvec3(0.5, 0.25, 2)));
    EXPECT_EQ(s.lighting.specular_model, SpecularModel::BlinnPhong);
    EXPECT_EQ(s.lighting.viewer, ViewerModel::Local);
}

TEST(SceneFile, PointLightKeysAndDefaults) {
    test::TempDir dir;
    const Scene d = load_text(dir, with(R"("lights": [{"type": "point", "position": [1, 2, 3]}])"));
    ASSERT_EQ(d.lighting.lights.size(), 1u);
    const Light& p = d.lighting.lights[0];
    EXPECT_EQ(p.type, LightType::Point);
    EXPECT_EQ(p.position, glm::dvec3(1, 2, 3));
    EXPECT_EQ(p.attenuation, glm::dvec3(1, 0, 0));
    EXPECT_TRUE(std::isinf(p.range));
    EXPECT_EQ(p.diffuse, glm::dvec3(1.0));
    EXPECT_EQ(p.specular, glm::dvec3(1.0));
    EXPECT_EQ(p.ambient, glm::dvec3(0.0));
    EXPECT_EQ(p.spot_cutoff, 180.0);

    const Scene s = load_text(dir, with(R"("lights": [{"type": "point", "position": [-1, 0, 4], "ambient": [0.1, 0.2, 0.3],
        "diffuse": [2, 3, 4], "specular": [0.5, 0.6, 0.7], "attenuation": [0, 0.5, 0.25], "range": 7.5}])"));
    const Light& q = s.lighting.lights[0];
    EXPECT_EQ(q.position, glm::dvec3(-1, 0, 4));
    EXPECT_EQ(q.ambient, glm::dvec3(0.1, 0.2, 0.3));
    EXPECT_EQ(q.diffuse, glm::dvec3(2, 3, 4));
    EXPECT_EQ(q.specular, glm::dvec3(0.5, 0.6, 0.7));
    EXPECT_EQ(q.attenuation, glm::dvec3(0, 0.5, 0.25));
    EXPECT_EQ(q.range, 7.5);
}

TEST(SceneFile, SpotLightKeysAndDefaults) {
    test::TempDir dir;
    const Scene d = load_text(dir, with(R"("lights": [{"type": "spot", "position": [0, 3, 0], "spot_direction": [0, -1, 0]}])"));
    const Light& a = d.lighting.lights.at(0);
    EXPECT_EQ(a.type, LightType::Spot);
    EXPECT_EQ(a.spot_direction, glm::dvec3(0, -1, 0));
    EXPECT_EQ(a.spot_cutoff, 180.0);
    EXPECT_EQ(a.spot_exponent, 0.0);
    EXPECT_GE(a.spot_inner_cutoff, a.spot_cutoff) << "no smooth edge unless asked for";
    EXPECT_EQ(a.attenuation, glm::dvec3(1, 0, 0));

    const Scene s = load_text(dir, with(R"("lights": [{"type": "spot", "position": [0, 3, 0], "spot_direction": [0, -2, 0],
        "spot_cutoff": 30, "spot_exponent": 200, "spot_inner_cutoff": 20, "attenuation": [1, 0, 0.1], "range": 10}])"));
    const Light& b = s.lighting.lights.at(0);
    EXPECT_EQ(b.spot_cutoff, 30.0);
    EXPECT_EQ(b.spot_exponent, 200.0) << "no upper limit of 128";
    EXPECT_EQ(b.spot_inner_cutoff, 20.0);
    EXPECT_EQ(b.attenuation, glm::dvec3(1, 0, 0.1));
    EXPECT_EQ(b.range, 10.0);
    // The edges of the allowed cutoffs.
    for (const char* c : {"0", "90", "180"})
        EXPECT_NO_THROW(load_text(dir, with(std::string(R"("lights": [{"type": "spot", "position": [0, 3, 0], "spot_direction": [0, -1, 0], "spot_cutoff": )") + c + "}]"))) << c;
    // With cutoff 180, a smooth edge may still start anywhere below it.
    EXPECT_EQ(load_text(dir, with(R"("lights": [{"type": "spot", "position": [0, 0, 0], "spot_direction": [0, -1, 0], "spot_inner_cutoff": 120}])"))
                  .lighting.lights.at(0).spot_inner_cutoff, 120.0);
}

TEST(SceneFile, SpecularModelAndViewer) {
    test::TempDir dir;
    const Scene s = load_text(dir, with(R"("specular_model": "phong", "viewer": "infinite")"));
    EXPECT_EQ(s.lighting.specular_model, SpecularModel::Phong);
    EXPECT_EQ(s.lighting.viewer, ViewerModel::Infinite);
    const Scene t = load_text(dir, with(R"("specular_model": "blinn-phong", "viewer": "local")"));
    EXPECT_EQ(t.lighting.specular_model, SpecularModel::BlinnPhong);
    EXPECT_EQ(t.lighting.viewer, ViewerModel::Local);
}

TEST(SceneFile, MaterialKeysDefaultsAndPrecedence) {
    test::TempDir dir;
    const std::string materials = R"("materials": {
        "plain": {"color": [0.2, 0.4, 0.6]},
        "full": {"ambient": [0.1, 0.1, 0.1], "diffuse": [0.7, 0.6, 0.5], "specular": [1, 0.9, 0.8], "emission": [5, 0, 0.5], "shininess": 500},
        "mixed": {"color": [0.2, 0.4, 0.6], "ambient": [0.05, 0.05, 0.05]},
        "diffuse-wins": {"diffuse": [0.9, 0.9, 0.9], "color": [0.2, 0.4, 0.6]},
        "empty": {}
    })";
    const std::string nodes = R"({"mesh": "cube", "material": "plain"}, {"mesh": "cube", "material": "full"},
        {"mesh": "cube", "material": "mixed"}, {"mesh": "cube", "material": "diffuse-wins"}, {"mesh": "cube", "material": "empty"},
        {"mesh": "cube"}, {"mesh": "cube", "material": {"specular": [0.5, 0.5, 0.5], "shininess": 8, "color": [1, 0, 0]}})";
    const Scene s = load_text(dir, with(materials, nodes));
    ASSERT_EQ(s.draws.size(), 7u);
    EXPECT_EQ(s.draws[0].material, Material::colored({0.2, 0.4, 0.6}));
    const Material& f = s.draws[1].material;
    EXPECT_EQ(f.ambient, glm::dvec3(0.1));
    EXPECT_EQ(f.diffuse, glm::dvec3(0.7, 0.6, 0.5));
    EXPECT_EQ(f.specular, glm::dvec3(1, 0.9, 0.8));
    EXPECT_EQ(f.emission, glm::dvec3(5, 0, 0.5)) << "emission may exceed 1";
    EXPECT_EQ(f.shininess, 500.0) << "no upper limit of 128";
    EXPECT_EQ(s.draws[2].material.ambient, glm::dvec3(0.05)) << "an explicit ambient wins over color";
    EXPECT_EQ(s.draws[2].material.diffuse, glm::dvec3(0.2, 0.4, 0.6));
    EXPECT_EQ(s.draws[3].material.diffuse, glm::dvec3(0.9)) << "an explicit diffuse wins over color, whatever the order";
    EXPECT_EQ(s.draws[3].material.ambient, glm::dvec3(0.2, 0.4, 0.6));
    EXPECT_EQ(s.draws[4].material, Material::colored(glm::dvec3(0.8))) << "an empty material is the default grey";
    EXPECT_EQ(s.draws[5].material, Material::colored(glm::dvec3(0.8)));
    const Material& inl = s.draws[6].material;
    EXPECT_EQ(inl.diffuse, glm::dvec3(1, 0, 0));
    EXPECT_EQ(inl.ambient, glm::dvec3(1, 0, 0));
    EXPECT_EQ(inl.specular, glm::dvec3(0.5));
    EXPECT_EQ(inl.shininess, 8.0);
    EXPECT_EQ(inl.emission, glm::dvec3(0.0));
}

TEST(SceneFile, MaterialsAreInheritedAndColorIsTheirShorthand) {
    test::TempDir dir;
    const std::string materials = R"("materials": {"shiny": {"color": [0.5, 0.5, 0.5], "specular": [1, 1, 1], "shininess": 64}},
        "groups": {"g": [{"mesh": "sphere"}]})";
    const std::string nodes = R"({"material": "shiny", "children": [{"mesh": "cube"}, {"mesh": "cube", "color": [0, 1, 0]}], "group": "g"},
        {"material": {"emission": [0, 0, 2]}, "color": [0.3, 0.3, 0.3], "children": [{"mesh": "cube"}]},
        {"color": [0.1, 0.2, 0.3], "children": [{"mesh": "plane", "material": {"specular": [1, 1, 1]}}]})";
    const Scene s = load_text(dir, with(materials, nodes));
    ASSERT_EQ(s.draws.size(), 5u);
    // Group members are drawn before the children (walk order: mesh, group, children).
    Material shiny = Material::colored(glm::dvec3(0.5));
    shiny.specular = glm::dvec3(1.0);
    shiny.shininess = 64;
    EXPECT_EQ(s.draws[0].material, shiny) << "a group inherits the node's material";
    EXPECT_EQ(s.draws[1].material, shiny) << "children inherit the whole material";
    EXPECT_EQ(s.draws[2].material, Material::colored({0, 1, 0})) << "a child's color replaces the inherited material";
    EXPECT_EQ(s.draws[3].material, Material::colored(glm::dvec3(0.3))) << "color wins over material on one node";
    Material spec;
    spec.specular = glm::dvec3(1.0);
    EXPECT_EQ(s.draws[4].material, spec) << "a child's material replaces the inherited colour whole";
}

// Lights of a model file placed by a scene node: positions by the whole matrix, directions by
// its 3x3 and normalized; a node's material replaces the model's.
TEST(SceneFile, ModelFileLightsAreTransformedAndMaterialsOverridden) {
    test::TempDir dir;
    const std::string b64 = "AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAA";  // one triangle
    const std::string gltf =
        R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0,1,2,3]}],)"
        R"("nodes":[{"mesh":0},{"extensions":{"KHR_lights_punctual":{"light":0}}},)"
        R"({"translation":[1,2,3],"extensions":{"KHR_lights_punctual":{"light":1}}},)"
        R"({"translation":[0,0,1],"extensions":{"KHR_lights_punctual":{"light":2}}}],)"
        R"("meshes":[{"primitives":[{"attributes":{"POSITION":0},"material":0}]}],"materials":[{"pbrMetallicRoughness":{"baseColorFactor":[1,0,0,1]}}],)"
        R"("accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3"}],)"
        R"("bufferViews":[{"buffer":0,"byteLength":36}],"buffers":[{"byteLength":36,"uri":"data:application/octet-stream;base64,)" + b64 + R"("}],)"
        R"("extensionsUsed":["KHR_lights_punctual"],"extensions":{"KHR_lights_punctual":{"lights":[)"
        R"({"type":"directional","intensity":2},{"type":"point","range":4},{"type":"spot","spot":{"outerConeAngle":0.5}}]}}})";
    dir.write("lit.gltf", gltf);
    // Under the node: x' = 2 x + 10 (scale 2 in x only), then a turn of 90 degrees about y.
    const std::string nodes = R"({"transform": [{"rotate": {"angle": 90, "axis": [0, 1, 0]}}, {"translate": [10, 0, 0]}, {"scale": [2, 1, 1]}],
        "mesh": {"file": "lit.gltf"}}, {"mesh": {"file": "lit.gltf"}, "material": {"color": [0, 0, 1], "specular": [1, 1, 1], "shininess": 16}})";
    const Scene s = load_text(dir, with("", nodes));
    ASSERT_EQ(s.draws.size(), 2u);
    EXPECT_EQ(s.draws[0].material, Material::colored({1, 0, 0})) << "the model's own material without an override";
    Material blue = Material::colored({0, 0, 1});
    blue.specular = glm::dvec3(1.0);
    blue.shininess = 16;
    EXPECT_EQ(s.draws[1].material, blue) << "a node's material replaces the model's whole";
    ASSERT_EQ(s.lighting.lights.size(), 6u);
    // Rotation by 90 degrees about y: (x, y, z) -> (z, y, -x).
    const Light& dir_light = s.lighting.lights[0];
    EXPECT_EQ(dir_light.type, LightType::Directional);
    EXPECT_NEAR(dir_light.direction.x, 1.0, 1e-12);  // the file's +Z, scaled by 1 in z, turned to +X
    EXPECT_NEAR(dir_light.direction.y, 0.0, 1e-12);
    EXPECT_NEAR(dir_light.direction.z, 0.0, 1e-12);
    EXPECT_EQ(dir_light.diffuse, glm::dvec3(2.0));
    EXPECT_EQ(dir_light.specular, glm::dvec3(2.0));
    const Light& point = s.lighting.lights[1];
    EXPECT_EQ(point.type, LightType::Point);
    // (1, 2, 3): scaled to (2, 2, 3), moved to (12, 2, 3), turned to (3, 2, -12).
    EXPECT_NEAR(point.position.x, 3.0, 1e-12);
    EXPECT_NEAR(point.position.y, 2.0, 1e-12);
    EXPECT_NEAR(point.position.z, -12.0, 1e-12);
    EXPECT_EQ(point.range, 4.0) << "a node's scale does not scale the range";
    EXPECT_EQ(point.attenuation, glm::dvec3(0, 0, 1));
    const Light& spot = s.lighting.lights[2];
    EXPECT_EQ(spot.type, LightType::Spot);
    // (0, 0, 1) -> (10, 0, 1) -> (1, 0, -10); its axis -Z -> (-1, 0, 0) after the turn.
    EXPECT_NEAR(spot.position.x, 1.0, 1e-12);
    EXPECT_NEAR(spot.position.z, -10.0, 1e-12);
    EXPECT_NEAR(spot.spot_direction.x, -1.0, 1e-12);
    EXPECT_NEAR(spot.spot_direction.y, 0.0, 1e-12);
    EXPECT_NEAR(spot.spot_direction.z, 0.0, 1e-12);
    EXPECT_NEAR(glm::length(spot.spot_direction), 1.0, 1e-12);
    EXPECT_NEAR(spot.spot_cutoff, 0.5 * 180.0 / 3.141592653589793, 1e-12);
    // The second instance: the file's lights as they are.
    EXPECT_EQ(s.lighting.lights[4].position, glm::dvec3(1, 2, 3));
    EXPECT_EQ(s.lighting.lights[5].spot_direction, glm::dvec3(0, 0, -1));
}

TEST(SceneFile, ModelFileLightsCountAgainstTheLimit) {
    test::TempDir dir;
    const std::string b64 = "AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAA";
    std::string nodes = R"({"mesh":0})", roots = "0";
    for (int i = 1; i <= 100; ++i) {
        nodes += R"(,{"extensions":{"KHR_lights_punctual":{"light":0}}})";
        roots += "," + std::to_string(i);
    }
    dir.write("lights.gltf", R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[)" + roots + R"(]}],"nodes":[)" + nodes +
                                 R"(],"meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}],)"
                                 R"("accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3"}],)"
                                 R"("bufferViews":[{"buffer":0,"byteLength":36}],"buffers":[{"byteLength":36,"uri":"data:application/octet-stream;base64,)" +
                                 b64 + R"("}],"extensionsUsed":["KHR_lights_punctual"],"extensions":{"KHR_lights_punctual":{"lights":[{"type":"point"}]}}})");
    // Two instances (200 lights) fit; three (300) do not.
    EXPECT_EQ(load_text(dir, with("", R"({"mesh": {"file": "lights.gltf"}}, {"mesh": {"file": "lights.gltf"}})")).lighting.lights.size(), 200u);
    try {
        load_text(dir, with("", R"({"mesh": {"file": "lights.gltf"}}, {"mesh": {"file": "lights.gltf"}}, {"mesh": {"file": "lights.gltf"}})"));
        ADD_FAILURE() << "accepted";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("nodes[2].mesh: the scene has more than 256 lights"), std::string::npos) << e.what();
    }
}

// The lighting example of docs/scene-format.md loads, and means what the text says.
TEST(SceneFile, TheDocsLightingExampleLoads) {
    const std::string doc = test::read_text(std::filesystem::path(LAMBERT_SOURCE_DIR) / "docs" / "scene-format.md");
    const std::size_t heading = doc.find("## An example of the lighting model");
    ASSERT_NE(heading, std::string::npos);
    const std::size_t from = doc.find("```json\n", heading);
    ASSERT_NE(from, std::string::npos);
    const std::size_t to = doc.find("```", from + 8);
    ASSERT_NE(to, std::string::npos);
    test::TempDir dir;
    const Scene s = load_text(dir, doc.substr(from + 8, to - from - 8));
    ASSERT_EQ(s.lighting.lights.size(), 3u);
    EXPECT_EQ(s.lighting.lights[0].specular, glm::dvec3(0.0));
    EXPECT_EQ(s.lighting.lights[1].type, LightType::Point);
    EXPECT_EQ(s.lighting.lights[1].specular, s.lighting.lights[1].diffuse);
    const Light& spot = s.lighting.lights[2];
    EXPECT_EQ(spot.type, LightType::Spot);
    // "on the floor, 4 units below it, it lights with 2 / (0.125 * 4^2) = 1"
    EXPECT_EQ(spot.diffuse.x / (spot.attenuation.z * 16.0), 1.0);
    EXPECT_EQ(spot.spot_cutoff, 30.0);
    EXPECT_EQ(spot.spot_inner_cutoff, 20.0);
    ASSERT_EQ(s.draws.size(), 4u);
    EXPECT_EQ(s.draws[2].material.emission, glm::dvec3(1, 0.8, 0.3));
    EXPECT_EQ(s.draws[3].material.shininess, 200.0);
}

struct KeyError {
    const char* extra;     // spliced into the scene (top level)
    const char* expect;    // a fragment: the JSON path and the reason
};

class SceneFileKeyError : public ::testing::TestWithParam<KeyError> {};

TEST_P(SceneFileKeyError, IsRefusedWithPathAndReason) {
    const KeyError c = GetParam();
    const std::string text = std::string(c.extra).rfind(R"({"mesh")", 0) == 0 ? with("", c.extra) : with(c.extra);
    // test::TempDir names its folder after the test, and a parameterized test's name has a '/'.
    const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                      ("lambert-scene-key-" + std::to_string(::getpid()) + "-" + std::to_string(std::hash<std::string>{}(c.extra)));
    std::filesystem::create_directories(dir);
    struct Cleanup {
        std::filesystem::path p;
        ~Cleanup() {
            std::error_code ec;
            std::filesystem::remove_all(p, ec);
        }
    } cleanup{dir};
    std::ofstream(dir / "scene.json") << text;
    try {
        load_scene_file(dir / "scene.json", {});
        FAIL() << "accepted: " << text;
    } catch (const InputError& e) {
        const std::string msg = e.what();
        EXPECT_NE(msg.find("scene.json: "), std::string::npos) << msg;
        EXPECT_NE(msg.find(c.expect), std::string::npos) << "expected '" << c.expect << "' in: " << msg;
    }
}

INSTANTIATE_TEST_SUITE_P(
    Lighting, SceneFileKeyError,
    ::testing::Values(
        // lights: type and keys that belong to another type
        KeyError{R"("lights": [{"type": "area", "position": [0, 0, 0]}])", "lights[0].type: unknown light type \"area\" (allowed: directional, point, spot)"},
        KeyError{R"("lights": [{"type": 1, "position": [0, 0, 0]}])", "lights[0].type: must be a string"},
        KeyError{R"("lights": [{"type": "point"}])", "lights[0]: missing required key \"position\""},
        KeyError{R"("lights": [{"type": "spot", "position": [0, 0, 0]}])", "lights[0]: missing required key \"spot_direction\""},
        KeyError{R"("lights": [{"type": "directional"}])", "lights[0]: missing required key \"direction\""},
        KeyError{R"("lights": [{"direction": [0, 1, 0], "position": [0, 1, 0]}])", "lights[0].position: does not apply to a directional light (only point and spot lights have it)"},
        KeyError{R"("lights": [{"direction": [0, 1, 0], "attenuation": [1, 0, 0]}])", "lights[0].attenuation: does not apply to a directional light"},
        KeyError{R"("lights": [{"direction": [0, 1, 0], "range": 3}])", "lights[0].range: does not apply to a directional light"},
        KeyError{R"("lights": [{"direction": [0, 1, 0], "spot_cutoff": 30}])", "lights[0].spot_cutoff: does not apply to a directional light (only spot lights have it)"},
        KeyError{R"("lights": [{"type": "point", "position": [0, 1, 0], "direction": [0, 1, 0]}])", "lights[0].direction: does not apply to a point light (only directional lights have it)"},
        KeyError{R"("lights": [{"type": "point", "position": [0, 1, 0], "spot_direction": [0, 1, 0]}])", "lights[0].spot_direction: does not apply to a point light (only spot lights have it)"},
        KeyError{R"("lights": [{"type": "point", "position": [0, 1, 0], "spot_exponent": 2}])", "lights[0].spot_exponent: does not apply to a point light"},
        KeyError{R"("lights": [{"type": "point", "position": [0, 1, 0], "spot_inner_cutoff": 2}])", "lights[0].spot_inner_cutoff: does not apply to a point light"},
        KeyError{R"("lights": [{"type": "spot", "position": [0, 1, 0], "spot_direction": [0, -1, 0], "direction": [0, 1, 0]}])", "lights[0].direction: does not apply to a spot light"},
        KeyError{R"("lights": [{"type": "point", "position": [0, 1, 0], "colour": [1, 1, 1]}])", "lights[0]: unknown key \"colour\""},
        // directions and positions
        KeyError{R"("lights": [{"type": "spot", "position": [0, 1, 0], "spot_direction": [0, 0, 0]}])", "lights[0].spot_direction: must not be the zero vector"},
        KeyError{R"("lights": [{"direction": [1e300, 1e300, 0]}])", "lights[0].direction: its length must be finite"},
        KeyError{R"("lights": [{"type": "point", "position": [0, "a", 0]}])", "lights[0].position[1]: must be a number"},
        // colours
        KeyError{R"("lights": [{"direction": [0, 1, 0], "specular": [0, -0.5, 0]}])", "lights[0].specular[1]: must be in [0.0, 1000000.0], got -0.5"},
        KeyError{R"("lights": [{"direction": [0, 1, 0], "ambient": [2e6, 0, 0]}])", "lights[0].ambient[0]: must be in [0.0, 1000000.0]"},
        KeyError{R"("lights": [{"direction": [0, 1, 0], "diffuse": [1, 1]}])", "lights[0].diffuse: must be an array of 3 numbers"},
        // attenuation
        KeyError{R"("lights": [{"type": "point", "position": [0, 1, 0], "attenuation": [1, -1, 0]}])", "lights[0].attenuation[1]: must be >= 0, got -1"},
        KeyError{R"("lights": [{"type": "point", "position": [0, 1, 0], "attenuation": [0, 0, 0]}])", "lights[0].attenuation: must not be all zero"},
        KeyError{R"("lights": [{"type": "point", "position": [0, 1, 0], "attenuation": [1, 0]}])", "lights[0].attenuation: must be an array of 3 numbers"},
        KeyError{R"("lights": [{"type": "point", "position": [0, 1, 0], "attenuation": 1}])", "lights[0].attenuation: must be an array of 3 numbers"},
        // range
        KeyError{R"("lights": [{"type": "point", "position": [0, 1, 0], "range": 0}])", "lights[0].range: must be > 0, got 0"},
        KeyError{R"("lights": [{"type": "spot", "position": [0, 1, 0], "spot_direction": [0, -1, 0], "range": -2}])", "lights[0].range: must be > 0, got -2"},
        // cone
        KeyError{R"("lights": [{"type": "spot", "position": [0, 1, 0], "spot_direction": [0, -1, 0], "spot_cutoff": 90.5}])", "lights[0].spot_cutoff: must be in [0, 90] (degrees) or exactly 180 (no cone), got 90.5"},
        KeyError{R"("lights": [{"type": "spot", "position": [0, 1, 0], "spot_direction": [0, -1, 0], "spot_cutoff": -1}])", "lights[0].spot_cutoff: must be in [0, 90]"},
        KeyError{R"("lights": [{"type": "spot", "position": [0, 1, 0], "spot_direction": [0, -1, 0], "spot_cutoff": 181}])", "lights[0].spot_cutoff: must be in [0, 90]"},
        KeyError{R"("lights": [{"type": "spot", "position": [0, 1, 0], "spot_direction": [0, -1, 0], "spot_exponent": -0.5}])", "lights[0].spot_exponent: must be >= 0, got -0.5"},
        KeyError{R"("lights": [{"type": "spot", "position": [0, 1, 0], "spot_direction": [0, -1, 0], "spot_cutoff": 30, "spot_inner_cutoff": 30}])", "lights[0].spot_inner_cutoff: must be in [0, spot_cutoff) = [0, 30.0) (degrees), got 30"},
        KeyError{R"("lights": [{"type": "spot", "position": [0, 1, 0], "spot_direction": [0, -1, 0], "spot_cutoff": 30, "spot_inner_cutoff": 40}])", "lights[0].spot_inner_cutoff: must be in [0, spot_cutoff)"},
        KeyError{R"("lights": [{"type": "spot", "position": [0, 1, 0], "spot_direction": [0, -1, 0], "spot_inner_cutoff": -1}])", "lights[0].spot_inner_cutoff: must be in [0, spot_cutoff) = [0, 180.0)"},
        // scene switches
        KeyError{R"("specular_model": "gouraud")", "specular_model: must be \"blinn-phong\" or \"phong\", got \"gouraud\""},
        KeyError{R"("specular_model": 2)", "specular_model: must be a string"},
        KeyError{R"("viewer": "orthographic")", "viewer: must be \"local\" or \"infinite\", got \"orthographic\""},
        // materials
        KeyError{R"("materials": {"m": {"color": [1.5, 0, 0]}})", "materials.m.color[0]: must be in [0.0, 1.0], got 1.5"},
        KeyError{R"("materials": {"m": {"ambient": [0, 0, -0.1]}})", "materials.m.ambient[2]: must be in [0.0, 1.0]"},
        KeyError{R"("materials": {"m": {"diffuse": [0, 2, 0]}})", "materials.m.diffuse[1]: must be in [0.0, 1.0]"},
        KeyError{R"("materials": {"m": {"specular": [0, 0, 1.01]}})", "materials.m.specular[2]: must be in [0.0, 1.0]"},
        KeyError{R"("materials": {"m": {"emission": [0, 0, 2e6]}})", "materials.m.emission[2]: must be in [0.0, 1000000.0]"},
        KeyError{R"("materials": {"m": {"shininess": -1}})", "materials.m.shininess: must be >= 0, got -1"},
        KeyError{R"("materials": {"m": {"shininess": "high"}})", "materials.m.shininess: must be a number"},
        KeyError{R"("materials": {"m": {"specular_exponent": 3}})", "materials.m: unknown key \"specular_exponent\""},
        KeyError{R"("materials": {"m": [1, 0, 0]})", "materials.m: must be an object"},
        KeyError{R"({"mesh": "cube", "material": {"emission": [-1, 0, 0]}})", "nodes[0].material.emission[0]: must be in [0.0, 1000000.0]"},
        KeyError{R"({"mesh": "cube", "material": {"shine": 3}})", "nodes[0].material: unknown key \"shine\""},
        KeyError{R"({"mesh": "cube", "material": 3})", "nodes[0].material: must be a string"}),
    [](const ::testing::TestParamInfo<KeyError>& param) { return "case" + std::to_string(param.index); });

}  // namespace
}  // namespace lambert
