// Output formats of `lambert render` through the real binary, read back with libpng and OpenEXR
// (decoders lambert did not write) and compared with the lecture's formula in double
// (math/reference.hpp): 16-bit PNG to one 16-bit step, OpenEXR float to float precision, half to
// half precision; unknown extensions refused; `-o -` carries the image and nothing else;
// --background and --transparent (alpha 0 exactly where a ray cast finds no surface).
#include <array>
#include <cmath>
#include <csetjmp>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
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
#include <png.h>
#include <sys/wait.h>
#include <unistd.h>

#include "image/output_format.hpp"
#include "math/raycast.hpp"
#include "math/reference.hpp"
#include "math/reference_camera.hpp"
#include "support/cli.hpp"

namespace lambert {
namespace {

namespace fs = std::filesystem;
using test::run_lambert;

// tests/data/reference/quads.json, restated: four lit quads facing +Z, edges on pixel boundaries.
constexpr Extent kSize{64, 64};
constexpr glm::dvec3 kBackground{0.2, 0.4, 0.6};
struct QuadSpec {
    glm::dvec2 centre;
    glm::dvec3 colour;
};
constexpr std::array<QuadSpec, 4> kQuads{{{{-1.25, 1.25}, {0.9, 0.5, 0.2}},
                                          {{1.25, 1.25}, {0.2, 0.8, 0.4}},
                                          {{-1.25, -1.25}, {0.6, 0.6, 0.9}},
                                          {{1.25, -1.25}, {0.1, 0.3, 0.7}}}};

std::string quads_scene() { return std::string(LAMBERT_SOURCE_DIR) + "/tests/data/reference/quads.json"; }

Camera quads_camera() {
    Camera c;
    c.eye = {0, 0, 4};
    c.target = {0, 0, 0};
    c.fov_y_degrees = 90;
    c.z_near = 1;
    return c;
}

// The formula at the centre of pixel (x, y), or nullopt where the ray meets no quad.
std::optional<glm::dvec3> formula_at(uint32_t x, uint32_t y) {
    const Ray ray = reference_ray(quads_camera(), kSize, x + 0.5, y + 0.5);
    Lighting lighting;
    lighting.ambient = {0.3, 0.3, 0.3};
    Light light = Light::directional({0.2, 0.3, 1.0}, {1.2, 1.1, 1.0});
    light.specular = {0, 0, 0};
    lighting.lights.push_back(light);
    for (const QuadSpec& q : kQuads) {
        const glm::dmat4 model = glm::scale(glm::translate(glm::dmat4(1.0), glm::dvec3(q.centre, 0.0)), glm::dvec3(0.75));
        if (const auto hit = intersect_quad(ray, model)) {
            SurfacePoint p;
            p.position = ray.origin + hit->t * ray.direction;
            p.normal = hit->normal;
            p.to_viewer = glm::normalize(quads_camera().eye - p.position);
            return shade(Material::colored(q.colour), lighting, p);
        }
    }
    return std::nullopt;
}

struct Png {
    uint32_t width = 0, height = 0, channels = 0, bit_depth = 0;
    std::vector<uint32_t> samples;  // row-major, channels per pixel, as stored
    uint32_t at(uint32_t x, uint32_t y, uint32_t c) const { return samples[(std::size_t(y) * width + x) * channels + c]; }
};

// libpng's low-level reader with no transformation: the samples exactly as the file holds them.
Png decode_png_raw(std::FILE* f) {
    Png out;
    png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
    png_infop info = png_create_info_struct(png);
    if (setjmp(png_jmpbuf(png))) {
        png_destroy_read_struct(&png, &info, nullptr);
        return Png{};
    }
    png_init_io(png, f);
    png_read_png(png, info, PNG_TRANSFORM_IDENTITY, nullptr);
    out.width = png_get_image_width(png, info);
    out.height = png_get_image_height(png, info);
    out.bit_depth = png_get_bit_depth(png, info);
    out.channels = png_get_channels(png, info);
    png_bytepp rows = png_get_rows(png, info);
    for (uint32_t y = 0; y < out.height; ++y)
        for (uint32_t i = 0; i < out.width * out.channels; ++i)
            out.samples.push_back(out.bit_depth == 16 ? (uint32_t(rows[y][2 * i]) << 8) | rows[y][2 * i + 1] : rows[y][i]);
    png_destroy_read_struct(&png, &info, nullptr);
    return out;
}

Png read_png_raw(const fs::path& path) {
    std::FILE* f = std::fopen(path.c_str(), "rb");
    if (!f) return Png{};
    Png out = decode_png_raw(f);
    std::fclose(f);
    return out;
}

struct Exr {
    uint32_t width = 0, height = 0;
    std::vector<float> rgba;
    std::vector<float> z;  // the Z channel, when there is one
    Imf::PixelType type = Imf::HALF;
    bool has_alpha = false;
    const float* at(uint32_t x, uint32_t y) const { return rgba.data() + 4 * (std::size_t(y) * width + x); }
};

Exr read_exr(const fs::path& path) {
    Imf::InputFile file(path.c_str());
    const Imath::Box2i dw = file.header().dataWindow();
    Exr out;
    out.width = uint32_t(dw.max.x - dw.min.x + 1);
    out.height = uint32_t(dw.max.y - dw.min.y + 1);
    out.rgba.assign(4 * std::size_t(out.width) * out.height, -1.0f);
    out.type = file.header().channels().findChannel("R")->type;
    out.has_alpha = file.header().channels().findChannel("A") != nullptr;
    Imf::FrameBuffer fb;
    const char* names[4] = {"R", "G", "B", "A"};
    for (int c = 0; c < 4; ++c)
        fb.insert(names[c], Imf::Slice::Make(Imf::FLOAT, out.rgba.data() + c, dw, 4 * sizeof(float),
                                             4 * sizeof(float) * out.width, 1, 1, 1.0));
    if (file.header().channels().findChannel("Z")) {
        out.z.assign(std::size_t(out.width) * out.height, -1.0f);
        fb.insert("Z", Imf::Slice::Make(Imf::FLOAT, out.z.data(), dw, sizeof(float), sizeof(float) * out.width));
    }
    file.setFrameBuffer(fb);
    file.readPixels(dw.min.y, dw.max.y);
    return out;
}

std::string slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), {}};
}

class OutputFormats : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() / ("lambert-output-" + std::to_string(::getpid()));
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }
    std::string out(const std::string& name) const { return (dir_ / name).string(); }
    test::CliResult render(const std::string& output, const std::string& extra = "") const {
        return run_lambert("render '" + quads_scene() + "' --size 64x64 --validation -o '" + output + "' " + extra);
    }
    fs::path dir_;
};

TEST(OutputSpecFor, ExtensionsFormatsAndBitDepths) {
    EXPECT_EQ(output_spec_for("a.png", "", 0, false, false).format, ImageFormat::png8);
    EXPECT_EQ(output_spec_for("A.PNG", "", 0, false, false).format, ImageFormat::png8);
    EXPECT_EQ(output_spec_for("a.png", "", 16, false, false).format, ImageFormat::png16);
    EXPECT_EQ(output_spec_for("a.exr", "", 0, false, false).format, ImageFormat::exr_half);
    EXPECT_EQ(output_spec_for("a.EXR", "exr", 32, true, true).format, ImageFormat::exr_float);
    EXPECT_EQ(output_spec_for("-", "", 0, false, false).format, ImageFormat::png8);
    EXPECT_EQ(output_spec_for("-", "exr", 0, false, false).format, ImageFormat::exr_half);
    EXPECT_EQ(output_spec_for("turn-{frame:04}.exr", "", 0, false, false).format, ImageFormat::exr_half);
    EXPECT_FALSE(output_spec_for("a.png", "", 0, false, false).needs_float());
    EXPECT_TRUE(output_spec_for("a.png", "", 16, false, false).needs_float());
    EXPECT_THROW(output_spec_for("a.jpg", "", 0, false, false), OutputFormatError);
    EXPECT_EQ(output_spec_for("a", "", 0, false, false).format, ImageFormat::png8);  // /dev/stdout, FIFOs
    EXPECT_EQ(output_spec_for("a", "exr", 0, false, false).format, ImageFormat::exr_half);
    EXPECT_THROW(output_spec_for("a.png", "exr", 0, false, false), OutputFormatError);
    EXPECT_THROW(output_spec_for("-", "tiff", 0, false, false), OutputFormatError);
    EXPECT_THROW(output_spec_for("a.png", "", 32, false, false), OutputFormatError);
    EXPECT_THROW(output_spec_for("a.exr", "", 8, false, false), OutputFormatError);
    EXPECT_THROW(output_spec_for("a.png", "", 0, false, true), OutputFormatError);  // Z needs EXR
}

TEST_F(OutputFormats, UnknownExtensionIsRefusedBeforeAnyFile) {
    for (const char* name : {"x.jpg", "x.tiff", "x.JPEG", "x.png.bak"}) {
        const auto r = render(out(name));
        EXPECT_EQ(r.exit_code, 2) << name << ": " << r.output;
        EXPECT_NE(r.output.find(std::string("'") + out(name) + "'"), std::string::npos) << r.output;
        EXPECT_FALSE(fs::exists(out(name))) << name;
    }
    const auto r = render(out("x.png"), "--bit-depth 32");
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find("8 or 16"), std::string::npos) << r.output;
}

TEST_F(OutputFormats, SixteenBitPngHoldsTheFormulaToOneStep) {
    ASSERT_EQ(render(out("q16.png"), "--bit-depth 16").exit_code, 0);
    const Png png = read_png_raw(out("q16.png"));
    ASSERT_EQ(png.bit_depth, 16u);
    ASSERT_EQ(png.channels, 3u);
    ASSERT_EQ(png.width, kSize.width);
    int worst = 0, compared = 0, saturated = 0;
    for (uint32_t y = 0; y < kSize.height; ++y)
        for (uint32_t x = 0; x < kSize.width; ++x) {
            const glm::dvec3 v = formula_at(x, y).value_or(kBackground);
            for (uint32_t c = 0; c < 3; ++c) {
                const int expect = int(std::lround(std::clamp(v[int(c)], 0.0, 1.0) * 65535.0));
                worst = std::max(worst, std::abs(int(png.at(x, y, c)) - expect));
                saturated += v[int(c)] > 1.0 ? 1 : 0;
            }
            ++compared;
        }
    EXPECT_LE(worst, 1) << "16-bit steps";
    EXPECT_GT(saturated, 0);
    std::printf("[output] 16-bit PNG: %d pixels, worst %d steps of 1/65535\n", compared, worst);
}

TEST_F(OutputFormats, SrgbPngHoldsTheEncodedFormulaToOneStep) {
    // --srgb: each linear value of the formula, clamped to [0, 1], through sRGB's encoding
    // function (IEC 61966-2-1), then rounded to 8 bits.
    ASSERT_EQ(render(out("srgb.png"), "--srgb").exit_code, 0);
    const Png png = read_png_raw(out("srgb.png"));
    ASSERT_EQ(png.bit_depth, 8u);
    ASSERT_EQ(png.width, kSize.width);
    auto encode = [](double v) { return v <= 0.0031308 ? 12.92 * v : 1.055 * std::pow(v, 1.0 / 2.4) - 0.055; };
    int worst = 0, brighter = 0;
    for (uint32_t y = 0; y < kSize.height; ++y)
        for (uint32_t x = 0; x < kSize.width; ++x) {
            const glm::dvec3 v = formula_at(x, y).value_or(kBackground);
            for (uint32_t c = 0; c < 3; ++c) {
                const double lin = std::clamp(v[int(c)], 0.0, 1.0);
                const int expect = int(std::lround(encode(lin) * 255.0));
                worst = std::max(worst, std::abs(int(png.at(x, y, c)) - expect));
                brighter += expect > int(std::lround(lin * 255.0)) + 10 ? 1 : 0;
            }
        }
    EXPECT_LE(worst, 1);
    EXPECT_GT(brighter, 100);  // the encoding is visible: mid-tones differ from the linear file
    std::printf("[output] sRGB PNG: worst %d steps\n", worst);
    // Only 8-bit PNG holds sRGB-encoded values.
    for (const auto& [name, extra] : {std::pair<const char*, const char*>{"x16.png", "--srgb --bit-depth 16"}, {"x.exr", "--srgb"}}) {
        const auto r = render(out(name), extra);
        EXPECT_EQ(r.exit_code, 2) << r.output;
        EXPECT_NE(r.output.find("--srgb"), std::string::npos) << r.output;
    }
}

TEST_F(OutputFormats, ExrFloatHoldsUnclampedValuesToFloatPrecision) {
    for (const bool full : {true, false}) {
        const std::string name = full ? "q32.exr" : "q16.exr";
        ASSERT_EQ(render(out(name), full ? "--bit-depth 32" : "").exit_code, 0) << name;
        const Exr exr = read_exr(out(name));
        ASSERT_EQ(exr.width, kSize.width);
        EXPECT_EQ(exr.type, full ? Imf::FLOAT : Imf::HALF);
        EXPECT_FALSE(exr.has_alpha);
        double worst = 0.0, largest = 0.0;
        for (uint32_t y = 0; y < kSize.height; ++y)
            for (uint32_t x = 0; x < kSize.width; ++x) {
                const glm::dvec3 v = formula_at(x, y).value_or(kBackground);
                for (int c = 0; c < 3; ++c) {
                    worst = std::max(worst, std::abs(double(exr.at(x, y)[c]) - v[c]) / std::abs(v[c]));
                    largest = std::max(largest, double(exr.at(x, y)[c]));
                }
            }
        // Float: a few float roundings (measured 1e-7); half: its 11-bit significand rounds to
        // within 2^-11 of the value.
        EXPECT_LE(worst, full ? 1e-6 : std::ldexp(1.0, -11)) << name;
        EXPECT_GT(largest, 1.2) << name << ": values above 1 kept";
        std::printf("[output] %s: worst relative error %.3g, largest value %.4f\n", name.c_str(), worst, largest);
    }
}

TEST_F(OutputFormats, StandardOutputCarriesTheImageAndNothingElse) {
    for (const std::string& extra : {std::string(""), std::string("--format exr --bit-depth 32")}) {
        const std::string ext = extra.empty() ? ".png" : ".exr";
        ASSERT_EQ(render(out("file" + ext), extra).exit_code, 0);
        // stdout and stderr to separate files (run_lambert would merge them).
        const std::string cmd = std::string(LAMBERT_BINARY) + " render '" + quads_scene() + "' --size 64x64 --explain -o - " +
                                extra + " > '" + out("stdout" + ext) + "' 2> '" + out("stderr.txt") + "'";
        const int status = std::system(cmd.c_str());
        ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << slurp(out("stderr.txt"));
        EXPECT_EQ(slurp(out("stdout" + ext)), slurp(out("file" + ext))) << "stdout must hold exactly the image";
        EXPECT_NE(slurp(out("stderr.txt")).find("variant:"), std::string::npos) << "--explain goes to stderr";
    }
    const auto r = render("-", "--frames 3");
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find("one image"), std::string::npos) << r.output;
    // A terminal as standard output is refused: script(1) (util-linux) gives the run a pty.
    if (std::system("command -v script > /dev/null") == 0) {
        const std::string tty = "script -qec \"" + std::string(LAMBERT_BINARY) + " render clear --size 8x8 -o -\" /dev/null";
        const int st = std::system((tty + " > /dev/null").c_str());
        EXPECT_TRUE(WIFEXITED(st) && WEXITSTATUS(st) == 2) << "a terminal on stdout must be refused";
    }
}

TEST_F(OutputFormats, BackgroundOverridesTheScenes) {
    ASSERT_EQ(render(out("bg.png"), "--background 0.6,0,1").exit_code, 0);
    const Png png = read_png_raw(out("bg.png"));
    ASSERT_EQ(png.width, kSize.width);
    int background = 0;
    for (uint32_t y = 0; y < kSize.height; ++y)
        for (uint32_t x = 0; x < kSize.width; ++x) {
            if (formula_at(x, y)) continue;
            ++background;
            ASSERT_EQ(png.at(x, y, 0), 153u);
            ASSERT_EQ(png.at(x, y, 1), 0u);
            ASSERT_EQ(png.at(x, y, 2), 255u);
        }
    EXPECT_GT(background, 1000);
    for (const char* bad : {"1,2", "0.1,0.2,1.5", "a,b,c", "0.1,0.2,0.3,", "nan,0,0"}) {
        const auto r = render(out("bad.png"), std::string("--background '") + bad + "'");
        EXPECT_EQ(r.exit_code, 2) << bad << ": " << r.output;
        EXPECT_FALSE(fs::exists(out("bad.png")));
    }
    EXPECT_EQ(render(out("bad.png"), "--background 0,0,0 --transparent").exit_code, 2);
}

TEST_F(OutputFormats, TransparentAlphaIsZeroExactlyWhereTheRayCastFindsNothing) {
    ASSERT_EQ(render(out("opaque.png")).exit_code, 0);
    ASSERT_EQ(render(out("alpha.png"), "--transparent").exit_code, 0);
    ASSERT_EQ(render(out("alpha16.png"), "--transparent --bit-depth 16").exit_code, 0);
    const Png opaque = read_png_raw(out("opaque.png")), alpha = read_png_raw(out("alpha.png")),
              alpha16 = read_png_raw(out("alpha16.png"));
    ASSERT_EQ(alpha.channels, 4u);
    ASSERT_EQ(alpha16.channels, 4u);
    ASSERT_EQ(alpha16.bit_depth, 16u);
    int empty = 0, covered = 0;
    for (uint32_t y = 0; y < kSize.height; ++y)
        for (uint32_t x = 0; x < kSize.width; ++x) {
            const auto v = formula_at(x, y);
            if (!v) {
                ++empty;
                for (uint32_t c = 0; c < 4; ++c) ASSERT_EQ(alpha.at(x, y, c), 0u) << x << "," << y;
                ASSERT_EQ(alpha16.at(x, y, 3), 0u);
                continue;
            }
            ++covered;
            ASSERT_EQ(alpha.at(x, y, 3), 255u) << x << "," << y;
            ASSERT_EQ(alpha16.at(x, y, 3), 65535u);
            for (uint32_t c = 0; c < 3; ++c) ASSERT_EQ(alpha.at(x, y, c), opaque.at(x, y, c)) << "colour kept";
        }
    EXPECT_GT(empty, 1000);
    EXPECT_GT(covered, 400);
}

// Coverage-weighted alpha: a slanted emissive cube at 4x MSAA, each pixel's alpha against a ray
// cast through Vulkan's four standard sample positions (the share of them on the cube).
TEST_F(OutputFormats, MultisampledAlphaIsTheCoveredShareOfTheSamples) {
    std::ofstream(dir_ / "cube.json") << R"({
      "lambert": 1,
      "camera": { "eye": [0, 0, 6], "target": [0, 0, 0], "up": [0, 1, 0], "fov_y": 40 },
      "ambient": [0, 0, 0],
      "lights": [ { "direction": [0, 0, 1], "diffuse": [0, 0, 0], "specular": [0, 0, 0] } ],
      "nodes": [ { "mesh": "cube",
                   "material": { "ambient": [0, 0, 0], "diffuse": [0, 0, 0], "emission": [0.9, 0.7, 0.1] },
                   "transform": [ { "rotate": { "angle": 33, "axis": [1, 2, 0.5] } } ] } ]
    })";
    const auto r = run_lambert("render '" + (dir_ / "cube.json").string() + "' --size 96x72 --msaa 4 --transparent "
                               "--bit-depth 32 --validation -o '" + out("cube.exr") + "'");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const Exr exr = read_exr(out("cube.exr"));
    ASSERT_TRUE(exr.has_alpha);
    const auto r8 = run_lambert("render '" + (dir_ / "cube.json").string() + "' --size 96x72 --msaa 4 --transparent "
                                "--validation -o '" + out("cube.png") + "'");
    ASSERT_EQ(r8.exit_code, 0) << r8.output;
    const Png png = read_png_raw(out("cube.png"));
    ASSERT_EQ(png.channels, 4u);
    const Extent size{96, 72};
    Camera cam;
    cam.eye = {0, 0, 6};
    cam.fov_y_degrees = 40;
    const glm::dmat4 model = glm::rotate(glm::dmat4(1.0), glm::radians(33.0), glm::normalize(glm::dvec3(1, 2, 0.5)));
    constexpr std::array<glm::dvec2, 4> kStandard4{{{0.375, 0.125}, {0.875, 0.375}, {0.125, 0.625}, {0.625, 0.875}}};
    const auto hits = [&](double x, double y) { return intersect_box(reference_ray(cam, size, x, y), model).has_value(); };
    int compared = 0, partial = 0;
    for (uint32_t y = 0; y < size.height; ++y)
        for (uint32_t x = 0; x < size.width; ++x) {
            int covered = 0;
            bool clear = true;  // no silhouette within 0.01 px of a sample
            for (const glm::dvec2 s : kStandard4) {
                const bool h = hits(x + s.x, y + s.y);
                for (const glm::dvec2 d : {glm::dvec2(0.01, 0.01), glm::dvec2(-0.01, -0.01), glm::dvec2(0.01, -0.01),
                                           glm::dvec2(-0.01, 0.01)})
                    clear = clear && hits(x + s.x + d.x, y + s.y + d.y) == h;
                covered += h ? 1 : 0;
            }
            if (!clear) continue;
            ++compared;
            partial += covered % 4 != 0 ? 1 : 0;
            ASSERT_EQ(exr.at(x, y)[3], float(covered) / 4.0f) << x << "," << y;
            // Premultiplied colour: the emission times the covered share.
            EXPECT_NEAR(exr.at(x, y)[0], 0.9 * covered / 4.0, 1e-6);
            // The 8-bit PNG: alpha round(255 k/4) (the resolve's k/4 rounded once, ties either
            // way), colour straight again: 0.9 * 255 = 229.5 within the two roundings of the
            // premultiplied value and the division.
            EXPECT_NEAR(double(png.at(x, y, 3)), 255.0 * covered / 4.0, 0.5 + 1e-9) << x << "," << y;
            if (covered > 0) {
                EXPECT_NEAR(double(png.at(x, y, 0)), 229.5, 3.0) << x << "," << y;
            }
        }
    EXPECT_GT(partial, 50) << "edge pixels with partial coverage";
    std::printf("[output] 4x MSAA alpha: %d pixels compared, %d partly covered\n", compared, partial);
}

// --depth-channel: each pixel's Z is the distance along the view axis of the surface a ray cast
// through the pixel centre (1x) or Vulkan's sample 0 (4x: the resolve keeps sample 0) meets,
// +infinity where it meets nothing (the scene has no far plane); float precision. Samples within
// 0.01 px of a silhouette or of a crease between two faces are left out (which face the
// rasterizer and the ray cast give there is a matter of rounding).
TEST_F(OutputFormats, DepthChannelIsTheViewAxisDistanceOfTheRayCast) {
    std::ofstream(dir_ / "cube.json") << R"({
      "lambert": 1,
      "camera": { "eye": [0.5, 0.3, 6], "target": [0, 0, 0], "up": [0, 1, 0], "fov_y": 40 },
      "nodes": [ { "mesh": "cube", "color": [0.9, 0.7, 0.1],
                   "transform": [ { "rotate": { "angle": 33, "axis": [1, 2, 0.5] } } ] } ]
    })";
    const Extent size{96, 72};
    Camera cam;
    cam.eye = {0.5, 0.3, 6};
    cam.fov_y_degrees = 40;
    const glm::dvec3 forward = glm::normalize(cam.target - cam.eye);
    const glm::dmat4 model = glm::rotate(glm::dmat4(1.0), glm::radians(33.0), glm::normalize(glm::dvec3(1, 2, 0.5)));
    const auto distance = [&](double x, double y) -> std::optional<double> {
        const Ray ray = reference_ray(cam, size, x, y);
        const auto hit = intersect_box(ray, model);
        if (!hit) return std::nullopt;
        return hit->t * glm::dot(ray.direction, forward);
    };
    const auto face = [&](double x, double y) {
        const auto hit = intersect_box(reference_ray(cam, size, x, y), model);
        return hit ? hit->face : -1;
    };
    for (const std::string msaa : {"1", "4"}) {
        const std::string name = "cube-z" + msaa + ".exr";
        const auto r = run_lambert("render '" + (dir_ / "cube.json").string() + "' --size 96x72 --bit-depth 32 --msaa " +
                                   msaa + " --depth-channel --validation -o '" + out(name) + "'");
        ASSERT_EQ(r.exit_code, 0) << r.output;
        const Exr exr = read_exr(out(name));
        ASSERT_EQ(exr.z.size(), std::size_t(size.width) * size.height) << "no Z channel";
        const glm::dvec2 at = msaa == "1" ? glm::dvec2(0.5, 0.5) : glm::dvec2(0.375, 0.125);
        int surface = 0, empty = 0;
        double worst = 0.0;
        for (uint32_t y = 0; y < size.height; ++y)
            for (uint32_t x = 0; x < size.width; ++x) {
                const auto d = distance(x + at.x, y + at.y);
                bool clear = true;  // no silhouette or crease between faces within 0.01 px
                const int f = face(x + at.x, y + at.y);
                for (const glm::dvec2 o : {glm::dvec2(0.01, 0.01), glm::dvec2(-0.01, -0.01), glm::dvec2(0.01, -0.01),
                                           glm::dvec2(-0.01, 0.01)})
                    clear = clear && face(x + at.x + o.x, y + at.y + o.y) == f;
                if (!clear) continue;
                const float z = exr.z[std::size_t(y) * size.width + x];
                if (!d) {
                    ++empty;
                    ASSERT_TRUE(std::isinf(z) && z > 0) << x << "," << y << ": " << z;
                    continue;
                }
                ++surface;
                const double e = std::abs(double(z) - *d) / *d;
                worst = std::max(worst, e);
            }
        EXPECT_GT(surface, 500) << msaa;
        EXPECT_GT(empty, 2000) << msaa;
        EXPECT_LE(worst, 1e-6) << msaa << "x: relative error of Z";
        std::printf("[output] Z at %sx: %d surface pixels, worst relative error %.3g\n", msaa.c_str(), surface, worst);
    }
    EXPECT_EQ(render(out("z.png"), "--depth-channel").exit_code, 2) << "PNG has no depth channel";
}

}  // namespace
}  // namespace lambert
