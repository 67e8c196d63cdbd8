// Scene files: the JSON format drives the ModelStack exactly like code does, and every
// malformed file is refused with the file, the JSON path and the reason.
#include <filesystem>
#include <string>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "render/variant.hpp"
#include "scene/bounds.hpp"
#include "scene/default_scene.hpp"
#include "scene/draw_list.hpp"
#include "scene/input_error.hpp"
#include "scene/scene_file.hpp"
#include "scene/scene_source.hpp"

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
                      BadCase{"future-version.json", "lambert: must be an integer in [1, 1], got 7"},
                      BadCase{"overflow.json", "non-finite"}, BadCase{"zero-bytes.json", "not valid JSON"},
                      BadCase{"too-deep.json", "nested deeper than 256"}, BadCase{"too-many-lights.json", "at most 8"}),
    [](const ::testing::TestParamInfo<BadCase>& param) {
        std::string n = param.param.file;
        for (char& ch : n)
            if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
        return n;
    });

TEST(BadSceneFile, EveryFileInTheFolderIsCovered) {
    std::size_t n = 0;
    for (const auto& e : std::filesystem::directory_iterator(kBad)) n += e.path().extension() == ".json";
    EXPECT_EQ(n, 32u) << "add new bad scene files to the table above";
}

}  // namespace
}  // namespace lambert
