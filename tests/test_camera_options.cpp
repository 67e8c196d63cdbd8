// The camera options through the CLI (render, render --frames): a camera given by options renders
// the same bytes as the same camera in a scene file; --explain prints a camera that, pasted into
// the scene file, renders the same bytes again; --view, --azimuth and --elevation against eyes
// computed here from their definitions (spherical angles, rotations written out); glTF cameras
// from the node hierarchy against the transform worked out by hand; every refusal exits 2.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <numbers>
#include <string>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <unistd.h>

#include "support/cli.hpp"

namespace lambert {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const std::string kSize = " --size 160x90";

// A scene file with a fitted camera (the default): a box and a sphere under one light.
const json kScene = json::parse(R"({
  "lambert": 1,
  "ambient": [0.2, 0.2, 0.2],
  "lights": [ { "direction": [-0.5, 0.8, 0.6] } ],
  "nodes": [
    { "mesh": "cube", "color": [0.8, 0.3, 0.2], "transform": [ { "translate": [1, 2, 3] }, { "scale": [1, 0.5, 2] } ] },
    { "mesh": "sphere", "color": [0.2, 0.5, 0.8], "transform": [ { "translate": [1.5, 2.0, 3.5] }, { "scale": 0.4 } ] }
  ]
})");
// The scene's bounds: the box's (the sphere, x 1.1 to 1.9, y 1.6 to 2.4, z 3.1 to 3.9, lies inside).
const glm::dvec3 kCentre{1, 2, 3}, kHalf{1, 0.5, 2};

std::string bytes(const fs::path& p) {
    std::ifstream f(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

glm::dvec3 vec(const json& j) { return {j.at(0).get<double>(), j.at(1).get<double>(), j.at(2).get<double>()}; }

double radians(double d) { return d * std::numbers::pi / 180.0; }

class CameraOptions : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() / ("lambert-camera-" + std::to_string(::getpid()));
        fs::create_directories(dir_);
        write("scene.json", kScene);
    }
    void TearDown() override { fs::remove_all(dir_); }

    fs::path write(const std::string& name, const json& doc) {
        std::ofstream(dir_ / name) << doc.dump(2);
        return dir_ / name;
    }
    // Renders `scene` with `options` and returns the camera --explain printed (the JSON object).
    json explained(const std::string& scene, const std::string& options, const std::string& out = "x.png") {
        const auto r = test::run_lambert("render " + scene + " " + options + kSize + " --explain -o " + (dir_ / out).string());
        EXPECT_EQ(r.exit_code, 0) << r.output;
        const std::size_t at = r.output.find("\ncamera: ");
        if (at == std::string::npos) {
            ADD_FAILURE() << "no camera line in:\n" << r.output;
            return json::object();
        }
        const std::size_t from = at + 9;
        return json::parse(r.output.substr(from, r.output.find('\n', from) - from));
    }
    std::string scene() const { return (dir_ / "scene.json").string(); }
    fs::path dir_;
};

TEST_F(CameraOptions, OptionsRenderTheSameBytesAsTheSameCameraInTheSceneFile) {
    const auto r = test::run_lambert("render " + scene() +
                                     " --validation --camera-position 4,3.5,9 --camera-target 1,2,2.5 --camera-up 0.1,1,0 "
                                     "--fov 50" + kSize + " -o " + (dir_ / "options.png").string());
    ASSERT_EQ(r.exit_code, 0) << r.output;
    json doc = kScene;
    doc["camera"] = json::parse(R"({"eye": [4, 3.5, 9], "target": [1, 2, 2.5], "up": [0.1, 1, 0], "fov_y": 50})");
    const auto f = test::run_lambert("render " + write("file.json", doc).string() + kSize + " -o " + (dir_ / "file.png").string());
    ASSERT_EQ(f.exit_code, 0) << f.output;
    EXPECT_EQ(bytes(dir_ / "options.png"), bytes(dir_ / "file.png"));
    const auto plain = test::run_lambert("render " + scene() + kSize + " -o " + (dir_ / "plain.png").string());
    ASSERT_EQ(plain.exit_code, 0) << plain.output;
    EXPECT_NE(bytes(dir_ / "options.png"), bytes(dir_ / "plain.png")) << "the options changed nothing";
}

// --explain's camera pasted into the scene file gives the same bytes, for a fitted view turned by
// azimuth and elevation, for the frames of a capture too.
TEST_F(CameraOptions, ExplainedCameraPastedIntoTheSceneFileRendersTheSameBytes) {
    const json cam = explained(scene(), "--view left --azimuth 20 --elevation 10", "options.png");
    // Printed to the last bit: (-1, 0, 0) turned 20 degrees about +Y, then raised 10 degrees.
    const glm::dvec3 expected(-std::cos(radians(20)) * std::cos(radians(10)), std::sin(radians(10)),
                              std::sin(radians(20)) * std::cos(radians(10)));
    EXPECT_LT(glm::length(glm::normalize(vec(cam["eye"]) - vec(cam["target"])) - expected), 1e-13);
    EXPECT_EQ(cam.size(), 5u) << cam.dump() << ": eye, target, up, fov_y, near (no far plane)";
    json doc = kScene;
    doc["camera"] = cam;
    const auto f = test::run_lambert("render " + write("pasted.json", doc).string() + kSize + " -o " + (dir_ / "pasted.png").string());
    ASSERT_EQ(f.exit_code, 0) << f.output;
    EXPECT_EQ(bytes(dir_ / "options.png"), bytes(dir_ / "pasted.png"));

    const auto a = test::run_lambert("render " + scene() + " --view left --azimuth 20 --elevation 10 --frames 2" + kSize +
                                     " -o " + (dir_ / "turn.png").string());
    ASSERT_EQ(a.exit_code, 0) << a.output;
    const auto b = test::run_lambert("render " + (dir_ / "pasted.json").string() + " --frames 2" + kSize + " -o " +
                                     (dir_ / "pasted-turn.png").string());
    ASSERT_EQ(b.exit_code, 0) << b.output;
    EXPECT_EQ(bytes(dir_ / "turn-0000.png"), bytes(dir_ / "options.png"));
    EXPECT_EQ(bytes(dir_ / "turn-0001.png"), bytes(dir_ / "pasted-turn-0001.png"));
}

// Every corner of the box lies inside the image, and one of them near its border: the fit.
void expect_fitted(const json& cam, const std::string& what) {
    const glm::dvec3 eye = vec(cam["eye"]), target = vec(cam["target"]), up = vec(cam["up"]);
    const glm::dvec3 f = glm::normalize(target - eye), r = glm::normalize(glm::cross(f, up)), u = glm::cross(r, f);
    const double ty = std::tan(radians(cam["fov_y"].get<double>()) / 2), tx = ty * 160.0 / 90.0;
    double widest = 0.0;
    for (int c = 0; c < 8; ++c) {
        const glm::dvec3 p = kCentre + kHalf * glm::dvec3(c & 1 ? 1 : -1, c & 2 ? 1 : -1, c & 4 ? 1 : -1) - eye;
        const double depth = glm::dot(p, f);
        ASSERT_GT(depth, cam["near"].get<double>()) << what;
        widest = std::max({widest, std::abs(glm::dot(p, r)) / (depth * tx), std::abs(glm::dot(p, u)) / (depth * ty)});
    }
    EXPECT_LE(widest, 1.0) << what;
    EXPECT_GT(widest, 0.8) << what << ": the scene does not fill the image";
}

TEST_F(CameraOptions, NamedViewsLookAtTheBoundsFromTheirSide) {
    struct View {
        const char* name;
        glm::dvec3 direction, up;  // target -> eye
    };
    const double s = 1.0 / std::sqrt(3.0);
    const View views[] = {{"front", {0, 0, 1}, {0, 1, 0}},  {"back", {0, 0, -1}, {0, 1, 0}}, {"right", {1, 0, 0}, {0, 1, 0}},
                          {"left", {-1, 0, 0}, {0, 1, 0}},  {"top", {0, 1, 0}, {0, 0, -1}}, {"bottom", {0, -1, 0}, {0, 0, 1}},
                          {"iso", {s, s, s}, {0, 1, 0}}};
    for (const View& v : views) {
        const json cam = explained(scene(), std::string("--view ") + v.name);
        const glm::dvec3 eye = vec(cam["eye"]), target = vec(cam["target"]);
        EXPECT_LT(glm::length(target - kCentre), 1e-12) << v.name;
        EXPECT_LT(glm::length(glm::normalize(eye - target) - v.direction), 1e-12) << v.name;
        EXPECT_EQ(vec(cam["up"]), v.up) << v.name;
        expect_fitted(cam, v.name);
    }
}

// From the front, azimuth a and elevation e put the eye along (cos e sin a, sin e, cos e cos a).
TEST_F(CameraOptions, AzimuthAndElevationTurnTheFittedFrontView) {
    const double pairs[][2] = {{30, 0}, {0, 30}, {-45, 20}, {120, -35}, {90, 0}};
    for (const auto& [a, e] : pairs) {
        const std::string what = "azimuth " + std::to_string(a) + ", elevation " + std::to_string(e);
        const json cam = explained(scene(), "--view front --azimuth " + std::to_string(a) + " --elevation " + std::to_string(e));
        const glm::dvec3 expected(std::cos(radians(e)) * std::sin(radians(a)), std::sin(radians(e)),
                                  std::cos(radians(e)) * std::cos(radians(a)));
        const glm::dvec3 eye = vec(cam["eye"]), target = vec(cam["target"]);
        EXPECT_LT(glm::length(glm::normalize(eye - target) - expected), 1e-12) << what;
        EXPECT_LT(glm::length(target - kCentre), 1e-12) << what;
        expect_fitted(cam, what);
    }
    // +90 from the front is the right view.
    EXPECT_LT(glm::length(vec(explained(scene(), "--view front --azimuth 90", "a.png")["eye"]) -
                          vec(explained(scene(), "--view right", "b.png")["eye"])),
              1e-12);
}

// Without --view the turns start from the scene's own camera: the scene file's fit direction
// (0, 0.35, 1) turned 90 degrees about +Y is (1, 0.35, 0); an explicit camera keeps its distance.
TEST_F(CameraOptions, AzimuthAndElevationTurnTheScenesOwnCamera) {
    {
        const json cam = explained(scene(), "--azimuth 90");
        const glm::dvec3 d = glm::normalize(vec(cam["eye"]) - vec(cam["target"]));
        EXPECT_LT(glm::length(d - glm::normalize(glm::dvec3(1, 0.35, 0))), 1e-12);
        expect_fitted(cam, "azimuth 90 of the scene's fit");
    }
    json doc = kScene;
    doc["camera"] = json::parse(R"({"eye": [1, 2, 13], "target": [1, 2, 3]})");
    const std::string file = write("explicit.json", doc).string();
    const json turned = explained(file, "--azimuth 90", "a.png");
    EXPECT_LT(glm::length(vec(turned["eye"]) - glm::dvec3(11, 2, 3)), 1e-12);
    EXPECT_EQ(vec(turned["target"]), glm::dvec3(1, 2, 3));
    const json raised = explained(file, "--elevation 30", "b.png");
    EXPECT_LT(glm::length(vec(raised["eye"]) - glm::dvec3(1, 2 + 10 * std::sin(radians(30)), 3 + 10 * std::cos(radians(30)))), 1e-12);
    // The near plane follows the eye, as for a scene-file camera without "near": 0.99 of the
    // depth of the box's nearest corner.
    EXPECT_NEAR(turned["near"].get<double>(), 0.99 * (10 - kHalf.x), 1e-12);
    EXPECT_FALSE(turned.contains("far"));
}

// two-cameras.gltf: camera 0 sits on node "eye" (translation (0, 0, 5)) under node "rig"
// (translation (0, 1, 0), rotation 90 degrees about +Y): R_y(90) (0, 0, 5) = (5, 0, 0), so the
// eye is at (5, 1, 0) and the view axis, R_y(90) (0, 0, -1), is -X.
TEST_F(CameraOptions, GltfCameraFromTheNodeHierarchy) {
    const std::string model = std::string(LAMBERT_SOURCE_DIR) + "/tests/data/cameras/two-cameras.gltf";
    const json cam = explained(model, "--camera-index 0 --validation");
    EXPECT_LT(glm::length(vec(cam["eye"]) - glm::dvec3(5, 1, 0)), 1e-9);
    EXPECT_LT(glm::length(vec(cam["target"]) - glm::dvec3(0, 1, 0)), 1e-9);  // on the axis, at the bounds' centre
    EXPECT_LT(glm::length(vec(cam["up"]) - glm::dvec3(0, 1, 0)), 1e-9);
    EXPECT_NEAR(cam["fov_y"].get<double>(), 0.6 * 180 / std::numbers::pi, 1e-12);
    EXPECT_EQ(cam["near"].get<double>(), 0.05);
    EXPECT_EQ(cam["far"].get<double>(), 100.0);

    // The same file under a scene-file node: the camera moves with it.
    json doc = json::parse(R"({"lambert": 1, "nodes": [ { "transform": [ { "translate": [10, 0, 0] } ] } ]})");
    fs::copy(model, dir_ / "two-cameras.gltf");
    doc["nodes"][0]["mesh"] = json{{"file", "two-cameras.gltf"}};
    const json placed = explained(write("placed.json", doc).string(), "--camera-index 0", "b.png");
    EXPECT_LT(glm::length(vec(placed["eye"]) - glm::dvec3(15, 1, 0)), 1e-9);

    const auto ortho = test::run_lambert("render " + model + " --camera-index 1" + kSize + " -o " + (dir_ / "o.png").string());
    EXPECT_EQ(ortho.exit_code, 2) << ortho.output;
    EXPECT_NE(ortho.output.find("--camera-index 1 (\"plan\") is an orthographic camera; lambert renders perspective "
                                "projections only"), std::string::npos) << ortho.output;
    const auto missing = test::run_lambert("render " + model + " --camera-index 2" + kSize + " -o " + (dir_ / "o.png").string());
    EXPECT_EQ(missing.exit_code, 2) << missing.output;
    EXPECT_NE(missing.output.find("defines 2 cameras (indices 0 to 1)"), std::string::npos) << missing.output;
    EXPECT_FALSE(fs::exists(dir_ / "o.png"));
}

TEST_F(CameraOptions, BadValuesAndContradictionsAreUsageErrors) {
    const std::string model = std::string(LAMBERT_SOURCE_DIR) + "/assets/models/box/Box.gltf";
    const std::pair<std::string, std::string> cases[] = {
        {"--camera-position 1,2", "--camera-position: '1,2' is not X,Y,Z (three numbers separated by commas)"},
        {"--camera-target 1,2,x", "is not X,Y,Z"},
        {"--fov abc", "--fov: 'abc' is not a number"},
        {"--fov 200", "--fov: 200 is outside 1 to 170"},
        {"--view sideways", "--view"},
        {"--azimuth 1e400", "is not a number"},
        {"--camera-index -1", "--camera-index: -1 is outside 0 to"},
        {"--view front --camera-position 1,2,3", "--view fits a camera to the scene; it cannot be combined with --camera-position"},
        {"--camera-up 0,0,0", "--camera-up must not be the zero vector"},
        {"--camera-position 0,0,0 --camera-target 0,0,0", "position and target are the same point"},
        {"--view front --camera-up 0,0,1", "is parallel to its view direction"},
        {"--view top --elevation 90", "--elevation 90.0 turns the view onto the camera's up vector"},
        {"--camera-index 0", "--camera-index 0: Box.gltf defines no camera"},
    };
    for (const auto& [options, message] : cases) {
        const auto r = test::run_lambert("render " + model + " " + options + kSize + " -o " + (dir_ / "bad.png").string());
        EXPECT_EQ(r.exit_code, 2) << options << ": " << r.output;
        EXPECT_NE(r.output.find(message), std::string::npos) << options << ": " << r.output;
        EXPECT_FALSE(fs::exists(dir_ / "bad.png")) << options;
    }
}

}  // namespace
}  // namespace lambert
