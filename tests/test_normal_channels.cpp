// `render --normal-channels` through the real binary, read back with OpenEXR's own reader, against
// normals that do not come from lambert's renderer: a turned cube's face normals rotated by its
// model matrix in double, an ellipsoid's normal from the analytic ray cast (normalize(A^-T n) at
// the hit, math/raycast.hpp), the back of a double-sided plane facing the viewer. Per pixel at 1x
// (the pixel centre) and 4x MSAA (the surface covering sample 0, shaded at the pixel centre as
// MSAA shades once per pixel); exactly 0 where nothing is drawn, which is also where Z is +inf.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfInputFile.h>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>
#include <unistd.h>

#include "math/raycast.hpp"
#include "math/reference_camera.hpp"
#include "support/cli.hpp"

namespace lambert {
namespace {

namespace fs = std::filesystem;
using test::run_lambert;

constexpr Extent kSize{96, 72};
// The pixel-space position whose surface the normal belongs to: the centre (1x), or sample 0 of
// Vulkan's standard 4x pattern (the resolve keeps sample 0, as for Z).
glm::dvec2 sample_of(const std::string& msaa) { return msaa == "1" ? glm::dvec2(0.5, 0.5) : glm::dvec2(0.375, 0.125); }

struct Exr {
    std::vector<float> rgb, n, z;  // 3, 3 and 1 floats per pixel
    bool has_normals = false, has_z = false;
    glm::dvec3 normal(uint32_t x, uint32_t y) const {
        const float* p = n.data() + 3 * (std::size_t(y) * kSize.width + x);
        return {p[0], p[1], p[2]};
    }
};

Exr read_exr(const fs::path& path) {
    Imf::InputFile file(path.c_str());
    const Imath::Box2i dw = file.header().dataWindow();
    EXPECT_EQ(dw.max.x - dw.min.x + 1, int(kSize.width));
    EXPECT_EQ(dw.max.y - dw.min.y + 1, int(kSize.height));
    const std::size_t pixels = std::size_t(kSize.width) * kSize.height;
    Exr out;
    out.rgb.assign(3 * pixels, -1.0f);
    out.n.assign(3 * pixels, -7.0f);
    out.z.assign(pixels, -1.0f);
    const Imf::ChannelList& ch = file.header().channels();
    out.has_normals = ch.findChannel("N.X") && ch.findChannel("N.Y") && ch.findChannel("N.Z");
    out.has_z = ch.findChannel("Z") != nullptr;
    if (out.has_normals) {
        EXPECT_EQ(ch.findChannel("N.X")->type, Imf::FLOAT);
    }
    Imf::FrameBuffer fb;
    const char* rgb[3] = {"R", "G", "B"};
    const char* n[3] = {"N.X", "N.Y", "N.Z"};
    for (int c = 0; c < 3; ++c) {
        fb.insert(rgb[c], Imf::Slice::Make(Imf::FLOAT, out.rgb.data() + c, dw, 3 * sizeof(float), 3 * sizeof(float) * kSize.width));
        if (out.has_normals)
            fb.insert(n[c], Imf::Slice::Make(Imf::FLOAT, out.n.data() + c, dw, 3 * sizeof(float), 3 * sizeof(float) * kSize.width));
    }
    if (out.has_z) fb.insert("Z", Imf::Slice::Make(Imf::FLOAT, out.z.data(), dw, sizeof(float), sizeof(float) * kSize.width));
    file.setFrameBuffer(fb);
    file.readPixels(dw.min.y, dw.max.y);
    return out;
}

Camera camera_at(glm::dvec3 eye) {
    Camera c;
    c.eye = eye;
    c.fov_y_degrees = 40;
    return c;
}

double max_component(const glm::dvec3& a, const glm::dvec3& b) {
    const glm::dvec3 d = glm::abs(a - b);
    return std::max({d.x, d.y, d.z});
}

class NormalChannels : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() / ("lambert-normals-" + std::to_string(::getpid()));
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }
    std::string path(const std::string& name) const { return (dir_ / name).string(); }
    std::string scene(const std::string& name, const std::string& json) const {
        std::ofstream(dir_ / name) << json;
        return path(name);
    }
    // Renders `scene` as a float OpenEXR with `options` and reads it back.
    Exr render(const std::string& scene_file, const std::string& name, const std::string& options) const {
        const auto r = run_lambert("render '" + scene_file + "' --size 96x72 --bit-depth 32 --validation " + options +
                                   " -o '" + path(name) + "'");
        EXPECT_EQ(r.exit_code, 0) << r.output;
        return read_exr(path(name));
    }
    fs::path dir_;
};

// Where nothing covers the sample, every component is exactly 0, and that is exactly where Z is
// +inf (both are sample 0's with MSAA): checked on every pixel, silhouettes included.
void expect_empty_where_z_is_infinite(const Exr& exr, const std::string& what) {
    int empty = 0;
    for (uint32_t y = 0; y < kSize.height; ++y)
        for (uint32_t x = 0; x < kSize.width; ++x) {
            const glm::dvec3 n = exr.normal(x, y);
            const bool zero = n == glm::dvec3(0.0);
            const bool inf = std::isinf(exr.z[std::size_t(y) * kSize.width + x]);
            ASSERT_EQ(zero, inf) << what << " pixel " << x << "," << y << ": N " << n.x << "," << n.y << "," << n.z;
            if (!zero) {
                ASSERT_NEAR(glm::length(n), 1.0, 1e-5) << what << " pixel " << x << "," << y;
            }
            empty += zero ? 1 : 0;
        }
    EXPECT_GT(empty, 1000) << what;
}

// A cube turned about a skew axis: each face's normal is its axis rotated by the model matrix.
// Per fragment and per vertex (Gouraud: the cube's vertices carry their face's normal) alike.
// Samples within 0.01 px of an edge between faces or of the silhouette are left out.
TEST_F(NormalChannels, TurnedCubeHasItsRotatedFaceNormals) {
    const std::string file = scene("cube.json", R"({
      "lambert": 1,
      "camera": { "eye": [0.5, 0.3, 6], "target": [0, 0, 0], "up": [0, 1, 0], "fov_y": 40 },
      "nodes": [ { "mesh": "cube", "color": [0.9, 0.7, 0.1],
                   "transform": [ { "rotate": { "angle": 33, "axis": [1, 2, 0.5] } } ] } ]
    })");
    const Camera cam = camera_at({0.5, 0.3, 6});
    const glm::dmat4 model = glm::rotate(glm::dmat4(1.0), glm::radians(33.0), glm::normalize(glm::dvec3(1, 2, 0.5)));
    const glm::dvec3 axes[6] = {{-1, 0, 0}, {1, 0, 0}, {0, -1, 0}, {0, 1, 0}, {0, 0, -1}, {0, 0, 1}};
    const auto face = [&](double x, double y) {
        const auto hit = intersect_box(reference_ray(cam, kSize, x, y), model);
        return hit ? hit->face : -1;
    };
    for (const std::string variant : {"", "--variant gouraud"})
        for (const std::string msaa : {"1", "4"}) {
            const std::string what = (variant.empty() ? "per fragment" : "gouraud") + std::string(" ") + msaa + "x";
            const Exr exr = render(file, "cube" + msaa + (variant.empty() ? "" : "g") + ".exr",
                                   variant + " --msaa " + msaa + " --normal-channels --depth-channel");
            ASSERT_TRUE(exr.has_normals && exr.has_z) << what;
            expect_empty_where_z_is_infinite(exr, what);
            const glm::dvec2 at = sample_of(msaa);
            int surface = 0, empty = 0, faces_seen = 0;
            bool seen[6] = {};
            double worst = 0.0;
            for (uint32_t y = 0; y < kSize.height; ++y)
                for (uint32_t x = 0; x < kSize.width; ++x) {
                    const double px = x + at.x, py = y + at.y;
                    const int f = face(px, py);
                    bool clear = true;
                    for (const glm::dvec2 o : {glm::dvec2(0.01, 0.01), glm::dvec2(-0.01, -0.01), glm::dvec2(0.01, -0.01),
                                               glm::dvec2(-0.01, 0.01)})
                        clear = clear && face(px + o.x, py + o.y) == f;
                    if (!clear) continue;
                    const glm::dvec3 n = exr.normal(x, y);
                    if (f < 0) {
                        ++empty;
                        ASSERT_EQ(n, glm::dvec3(0.0)) << what << " background pixel " << x << "," << y;
                        continue;
                    }
                    ++surface;
                    if (!seen[f]) ++faces_seen;
                    seen[f] = true;
                    const glm::dvec3 expected = glm::normalize(glm::dmat3(model) * axes[f]);
                    worst = std::max(worst, max_component(n, expected));
                }
            EXPECT_GT(surface, 500) << what;
            EXPECT_GT(empty, 2000) << what;
            EXPECT_EQ(faces_seen, 3) << what;
            EXPECT_LE(worst, 1e-5) << what << ": largest component error";
            std::printf("[normals] cube %s: %d surface pixels, largest component error %.3g\n", what.c_str(), surface, worst);
        }
}

// An ellipsoid (a finely tessellated sphere, scaled non-uniformly and turned: the full variant's
// normal matrix): the analytic normal at the ray cast's hit through the pixel centre, on pixels
// whose centre and corners all hit it and that face the viewer (|n.v| > 0.5). At 1x within 1e-3
// per component (the interpolated normals of a 256 x 128 sphere; measured 2.1e-4). At 4x the
// fragment that covers sample 0 is shaded at the pixel centre, extrapolated when its sub-pixel
// triangle does not cover the centre, so within 2e-3 (measured 1.2e-3; up to 5e-3 nearer the
// silhouette, at |n.v| 0.3 to 0.43, where the normal turns fast across the screen).
TEST_F(NormalChannels, EllipsoidHasTheAnalyticNormalOfTheRayCast) {
    const std::string file = scene("ellipsoid.json", R"({
      "lambert": 1,
      "camera": { "eye": [0, 0, 4.5], "target": [0, 0, 0], "up": [0, 1, 0], "fov_y": 40 },
      "nodes": [ { "mesh": { "type": "sphere", "segments": 256, "rings": 128 }, "color": [0.8, 0.3, 0.2],
                   "transform": [ { "rotate": { "angle": 40, "axis": [0.2, 0, 1] } }, { "scale": [1.3, 0.8, 1.0] } ] } ]
    })");
    const Camera cam = camera_at({0, 0, 4.5});
    const glm::dmat4 model = glm::scale(glm::rotate(glm::dmat4(1.0), glm::radians(40.0), glm::normalize(glm::dvec3(0.2, 0, 1))),
                                        glm::dvec3(1.3, 0.8, 1.0));
    for (const std::string variant : {"", "--variant gouraud"})
        for (const std::string msaa : {"1", "4"}) {
            const std::string what = (variant.empty() ? "per fragment" : "gouraud") + std::string(" ") + msaa + "x";
            const Exr exr = render(file, "ellipsoid" + msaa + (variant.empty() ? "" : "g") + ".exr",
                                   variant + " --msaa " + msaa + " --normal-channels --depth-channel");
            ASSERT_TRUE(exr.has_normals) << what;
            expect_empty_where_z_is_infinite(exr, what);
            const glm::dvec2 at = sample_of(msaa);
            int interior = 0, empty = 0;
            double worst = 0.0;
            for (uint32_t y = 0; y < kSize.height; ++y)
                for (uint32_t x = 0; x < kSize.width; ++x) {
                    const glm::dvec3 n = exr.normal(x, y);
                    // The mesh is inscribed in the ellipsoid: where the ray cast misses, so does it.
                    if (!intersect_ellipsoid(reference_ray(cam, kSize, x + at.x, y + at.y), model)) {
                        ++empty;
                        ASSERT_EQ(n, glm::dvec3(0.0)) << what << " background pixel " << x << "," << y;
                        continue;
                    }
                    const Ray ray = reference_ray(cam, kSize, x + 0.5, y + 0.5);
                    const auto hit = intersect_ellipsoid(ray, model);
                    bool inside = hit && std::abs(glm::dot(hit->normal, ray.direction)) > 0.5;
                    for (const glm::dvec2 c : {glm::dvec2(0, 0), glm::dvec2(1, 0), glm::dvec2(0, 1), glm::dvec2(1, 1)})
                        inside = inside && intersect_ellipsoid(reference_ray(cam, kSize, x + c.x, y + c.y), model);
                    if (!inside) continue;
                    ++interior;
                    worst = std::max(worst, max_component(n, hit->normal));
                }
            EXPECT_GT(interior, 1000) << what;
            EXPECT_GT(empty, 2000) << what;
            EXPECT_LE(worst, msaa == "1" ? 1e-3 : 2e-3) << what << ": largest component error";
            std::printf("[normals] ellipsoid %s: %d interior pixels, largest component error %.3g\n", what.c_str(), interior,
                        worst);
        }
}

// The back of a double-sided plane is lit with the flipped normal, and so its normal faces the
// viewer. The scene has no light at all (the ambient variant, which reads no normal): with normal
// channels it gets the rigid one, and its colours stay those of the ambient term.
TEST_F(NormalChannels, BackOfADoubleSidedPlaneFacesTheViewer) {
    const std::string file = scene("plane.json", R"({
      "lambert": 1, "ambient": [0.5, 0.5, 0.5], "lights": [],
      "camera": { "eye": [0, 0, 6], "target": [0, 0, 0], "up": [0, 1, 0], "fov_y": 40 },
      "nodes": [ { "mesh": "plane", "color": [0.4, 0.6, 0.8], "double_sided": true,
                   "transform": [ { "rotate": { "angle": -120, "axis": [1, 0.2, 0] } } ] } ]
    })");
    const Camera cam = camera_at({0, 0, 6});
    const glm::dmat4 model = glm::rotate(glm::dmat4(1.0), glm::radians(-120.0), glm::normalize(glm::dvec3(1, 0.2, 0)));
    // The plane is y = 0 in its own space, facing +Y: the quad [-1,1]^2 at z = 0 turned onto it.
    const glm::dmat4 quad = model * glm::rotate(glm::dmat4(1.0), glm::radians(-90.0), glm::dvec3(1, 0, 0));
    const glm::dvec3 front = glm::normalize(glm::dmat3(model) * glm::dvec3(0, 1, 0));
    ASSERT_LT(glm::dot(front, cam.eye), 0.0) << "the camera must see the plane's back";
    const auto r = run_lambert("render '" + file + "' --size 96x72 --bit-depth 32 --explain --validation --normal-channels -o '" +
                               path("plane.exr") + "'");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("variant: rigid (the normal channels need normals"), std::string::npos) << r.output;
    const Exr exr = read_exr(path("plane.exr"));
    const Exr plain = render(file, "plain.exr", "");  // the same scene without normal channels
    EXPECT_FALSE(plain.has_normals);
    EXPECT_EQ(exr.rgb, plain.rgb) << "the normal channels changed the colours";
    int back = 0;
    for (uint32_t y = 0; y < kSize.height; ++y)
        for (uint32_t x = 0; x < kSize.width; ++x) {
            const auto hit = [&](double dx, double dy) {
                return intersect_quad(reference_ray(cam, kSize, x + 0.5 + dx, y + 0.5 + dy), quad).has_value();
            };
            const bool h = hit(0, 0);
            if (h != hit(0.01, 0.01) || h != hit(-0.01, -0.01) || h != hit(0.01, -0.01) || h != hit(-0.01, 0.01)) continue;
            const glm::dvec3 n = exr.normal(x, y);
            if (!h) {
                ASSERT_EQ(n, glm::dvec3(0.0)) << x << "," << y;
                continue;
            }
            ++back;
            ASSERT_LE(max_component(n, -front), 1e-5) << x << "," << y << ": " << n.x << "," << n.y << "," << n.z;
        }
    EXPECT_GT(back, 500);
}

// The option's refusals: PNG has no normal channels; the ambient variant has no normal.
TEST_F(NormalChannels, RefusedWithoutOpenExrOrWithoutNormals) {
    const auto png = run_lambert("render --size 32x32 --normal-channels -o '" + path("n.png") + "'");
    EXPECT_EQ(png.exit_code, 2) << png.output;
    EXPECT_NE(png.output.find("needs an OpenEXR output"), std::string::npos) << png.output;
    const auto ambient = run_lambert("render --size 32x32 --variant ambient --normal-channels -o '" + path("n.exr") + "'");
    EXPECT_EQ(ambient.exit_code, 2) << ambient.output;
    EXPECT_NE(ambient.output.find("has no normals"), std::string::npos) << ambient.output;
    EXPECT_FALSE(fs::exists(path("n.png")) || fs::exists(path("n.exr")));
}

}  // namespace
}  // namespace lambert
