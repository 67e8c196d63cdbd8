// Batches: several inputs in one `lambert render` give exactly the files separate runs give
// (single frames, captures, EXR, --ref), on one device whose renderer builds each pipeline shape
// once (Renderer's cache: a scene of a shape seen before builds nothing, and draws the same
// pixels as a fresh renderer); names that would collide are refused before anything runs.
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <unistd.h>

#include "math/model_stack.hpp"
#include "render/offscreen_target.hpp"
#include "render/renderer.hpp"
#include "scene/procedural.hpp"
#include "support/cli.hpp"
#include "support/gpu_fixture.hpp"

namespace lambert {
namespace {

namespace fs = std::filesystem;
using test::run_lambert;

const std::string kAssets = std::string(LAMBERT_SOURCE_DIR) + "/assets";

std::string slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), {}};
}

// ---- the renderer's pipeline cache ----

Scene sphere(const glm::dvec3& colour, bool specular) {
    Scene s;
    s.name = "sphere";
    s.meshes.push_back(make_sphere(24, 12));
    Material m = Material::colored(colour);
    if (specular) {
        m.specular = {1, 1, 1};
        m.shininess = 30;
    }
    s.draws.push_back({0, glm::dmat4(1.0), m, false});
    s.lighting.ambient = {0.2, 0.2, 0.2};
    s.lighting.lights.push_back(Light::directional({0.3, 0.5, 1.0}, {0.9, 0.9, 0.9}));
    s.camera.eye = {0, 0, 4};
    return s;
}

class PipelineCache : public test::GpuTest {};

TEST_F(PipelineCache, AShapeSeenBeforeBuildsNothingAndDrawsTheSamePixels) {
    const Extent size{64, 48};
    Renderer renderer(context(), OffscreenTarget::kFormat);
    HeadlessFrames frames(context(), size);
    renderer.set_scene(sphere({0.8, 0.2, 0.2}, false));
    EXPECT_EQ(renderer.pipelines_built(), 1u);
    renderer.set_scene(sphere({0.2, 0.8, 0.2}, false));  // other colour, same shape
    EXPECT_EQ(renderer.pipelines_built(), 1u) << "the same features must reuse the pipeline";
    renderer.set_scene(sphere({0.2, 0.2, 0.8}, true));  // a highlight: another shape
    EXPECT_EQ(renderer.pipelines_built(), 2u);
    const Scene back = sphere({0.5, 0.5, 0.1}, false);
    renderer.set_scene(back);  // the first shape again
    EXPECT_EQ(renderer.pipelines_built(), 2u);
    const RgbaImage reused = RgbaImage::copy_of(frames.render(renderer, back.camera));
    EXPECT_EQ(reused.pixels, render(back, size).pixels) << "a cached pipeline draws what a fresh renderer draws";
}

// ---- through the command line ----

class Batch : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() / ("lambert-batch-" + std::to_string(::getpid()));
        fs::create_directories(dir_ / "batch");
        fs::create_directories(dir_ / "single");
    }
    void TearDown() override { fs::remove_all(dir_); }
    fs::path dir_;
    const std::vector<std::string> inputs_ = {kAssets + "/models/box/Box.gltf", kAssets + "/models/spot-obj/spot.obj",
                                              kAssets + "/scenes/shapes.json", kAssets + "/scenes/classic.json",
                                              kAssets + "/scenes/lecture.json"};
    std::string all() const {
        std::string s;
        for (const auto& i : inputs_) s += "'" + i + "' ";
        return s;
    }
    static std::string stem(const std::string& p) { return fs::path(p).stem().string(); }
};

TEST_F(Batch, GivesTheBytesOfSeparateRuns) {
    for (const std::string& opts : {std::string("--size 96x54"), std::string("--size 64x36 --bit-depth 32 --msaa 4")}) {
        const std::string ext = opts.find("bit-depth") != std::string::npos ? ".exr" : ".png";
        fs::remove_all(dir_ / "batch");
        fs::create_directories(dir_ / "batch");
        const auto b = run_lambert("render " + all() + opts + " --validation -o '" + (dir_ / "batch").string() + "/{model}" + ext + "'");
        ASSERT_EQ(b.exit_code, 0) << b.output;
        for (const auto& in : inputs_) {
            const fs::path single = dir_ / "single" / (stem(in) + ext);
            ASSERT_EQ(run_lambert("render '" + in + "' " + opts + " -o '" + single.string() + "'").exit_code, 0) << in;
            const std::string a = slurp(dir_ / "batch" / (stem(in) + ext)), s = slurp(single);
            ASSERT_FALSE(a.empty()) << in;
            EXPECT_EQ(a, s) << in << " (" << opts << "): the batch's file differs from a run of its own";
        }
    }
}

TEST_F(Batch, CapturesOfEachInputGiveTheBytesOfSeparateRuns) {
    const std::string two = "'" + inputs_[0] + "' '" + inputs_[2] + "'";
    const auto b = run_lambert("render " + two + " --frames 3 --size 48x32 -o '" + (dir_ / "batch").string() +
                               "/{model}-{frame:02}.png'");
    ASSERT_EQ(b.exit_code, 0) << b.output;
    for (const int i : {0, 2}) {
        const std::string in = inputs_[std::size_t(i)];
        ASSERT_EQ(run_lambert("render '" + in + "' --frames 3 --size 48x32 -o '" + (dir_ / "single").string() + "/" +
                              stem(in) + "-{frame:02}.png'")
                      .exit_code,
                  0);
        for (const char* k : {"00", "01", "02"}) {
            const std::string name = stem(in) + "-" + k + ".png";
            EXPECT_EQ(slurp(dir_ / "batch" / name), slurp(dir_ / "single" / name)) << name;
        }
    }
}

TEST_F(Batch, ExplainShowsThePipelinesReused) {
    // shapes.json and a copy of it: the second input, of the same shape, builds nothing new; the
    // count printed is the run's total.
    fs::create_directories(dir_ / "copy");
    fs::copy_file(inputs_[2], dir_ / "copy" / "shapes-again.json");
    const auto r = run_lambert("render '" + inputs_[2] + "' '" + (dir_ / "copy" / "shapes-again.json").string() +
                               "' --size 32x18 --explain -o '" + (dir_ / "batch").string() + "/{model}.png'");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const auto first = r.output.find("pipelines built in this run: 1");
    ASSERT_NE(first, std::string::npos) << r.output;
    EXPECT_NE(r.output.find("pipelines built in this run: 1", first + 1), std::string::npos)
        << "the second input of the same shape must reuse the pipeline: " << r.output;
}

TEST_F(Batch, NamesThatWouldCollideAreRefusedBeforeAnything) {
    const auto no_model = run_lambert("render " + all() + " --size 32x18 -o '" + (dir_ / "batch" / "x.png").string() + "'");
    EXPECT_EQ(no_model.exit_code, 2) << no_model.output;
    EXPECT_NE(no_model.output.find("need {model}"), std::string::npos) << no_model.output;
    EXPECT_TRUE(fs::is_empty(dir_ / "batch"));
    const auto same = run_lambert("render '" + kAssets + "/models/box/Box.gltf' '" + kAssets + "/models/box/Box.glb' -o '" +
                                  (dir_ / "batch").string() + "/{model}.png'");
    EXPECT_EQ(same.exit_code, 2) << same.output;
    EXPECT_NE(same.output.find("same {model} name 'Box'"), std::string::npos) << same.output;
    EXPECT_EQ(run_lambert("render " + all() + " -o - > /dev/null").exit_code, 2);
    EXPECT_EQ(run_lambert("render " + all() + " --ref '" + (dir_ / "ref.png").string() + "'").exit_code, 2);
}

TEST_F(Batch, AnInputThatCannotBeLoadedStopsTheBatchWithItsCode) {
    std::ofstream(dir_ / "broken.json") << "{ \"lambert\": 1, \"nodes\": [ { \"mesh\": \"teapot\" } ] }";
    const auto r = run_lambert("render '" + inputs_[0] + "' '" + (dir_ / "broken.json").string() + "' '" + inputs_[2] +
                               "' --size 32x18 -o '" + (dir_ / "batch").string() + "/{model}.png'");
    EXPECT_EQ(r.exit_code, 3) << r.output;
    EXPECT_NE(r.output.find("broken.json"), std::string::npos) << r.output;
    EXPECT_TRUE(fs::exists(dir_ / "batch" / "Box.png")) << "earlier inputs are written";
    EXPECT_FALSE(fs::exists(dir_ / "batch" / "shapes.png")) << "later ones are not started";
}

TEST_F(Batch, ReferencesByModelAndAFailureDoesNotStopTheOthers) {
    // References: each input rendered once on its own; one of them then replaced by another image.
    for (const auto& in : inputs_)
        ASSERT_EQ(run_lambert("render '" + in + "' --size 48x32 -o '" + (dir_ / "single" / (stem(in) + ".png")).string() + "'").exit_code, 0);
    fs::copy_file(dir_ / "single" / "classic.png", dir_ / "single" / "shapes.png", fs::copy_options::overwrite_existing);
    const auto r = run_lambert("render " + all() + " --size 48x32 --ref '" + (dir_ / "single").string() +
                               "/{model}.png' --diff '" + (dir_ / "batch").string() + "/{model}-diff.png'");
    EXPECT_EQ(r.exit_code, 8) << r.output;
    EXPECT_NE(r.output.find("shapes.png: differs"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("lecture.png: matches"), std::string::npos) << "inputs after the failure still run: " << r.output;
    EXPECT_TRUE(fs::exists(dir_ / "batch" / "shapes-diff.png"));
    EXPECT_FALSE(fs::exists(dir_ / "batch" / "Box-diff.png"));
}

}  // namespace
}  // namespace lambert
