// Reference images: the metric (image/image_compare.hpp) on images built by hand; `render --ref`
// and `lambert diff` through the real binary against tests/data/reference/quads.png, whose pixels
// come from the lecture's formula (make_quads.py, no lambert code), and against copies of it with
// one pixel changed, written with libpng's own writer; the image readers on broken files.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <png.h>
#include <unistd.h>

#include "image/image_compare.hpp"
#include "image/image_read.hpp"
#include "support/cli.hpp"

namespace lambert {
namespace {

namespace fs = std::filesystem;
using test::run_lambert;

const std::string kRefDir = std::string(LAMBERT_SOURCE_DIR) + "/tests/data/reference";

RgbaImageF flat(uint32_t w, uint32_t h, float v) {
    RgbaImageF img;
    img.width = w;
    img.height = h;
    img.pixels.assign(4 * std::size_t(w) * h, v);
    for (std::size_t i = 3; i < img.pixels.size(); i += 4) img.pixels[i] = 1.0f;
    return img;
}

TEST(CompareImages, ThresholdIsTheLargestChannelDifferenceInEightBitSteps) {
    const RgbaImageF ref = flat(10, 10, 100.0f / 255.0f);
    RgbaImageF img = ref;
    CompareOptions o;  // threshold 1 step, nothing allowed
    EXPECT_TRUE(compare_images(img.view(), ref.view(), o).passed);
    img.pixels[4 * 7 + 1] = 101.0f / 255.0f;  // one channel of one pixel, one step: at the threshold
    CompareResult r = compare_images(img.view(), ref.view(), o);
    EXPECT_TRUE(r.passed);
    EXPECT_EQ(r.off, 0u);
    EXPECT_NEAR(r.max_steps, 1.0, 1e-6);
    img.pixels[4 * 7 + 1] = 102.0f / 255.0f;  // two steps: above it
    r = compare_images(img.view(), ref.view(), o);
    EXPECT_FALSE(r.passed);
    EXPECT_EQ(r.off, 1u);
    EXPECT_EQ(r.max_x, 7u);
    EXPECT_EQ(r.max_y, 0u);
    o.allowed_percent = 1.0;  // 1 of 100 pixels may be off
    EXPECT_TRUE(compare_images(img.view(), ref.view(), o).passed);
    o.allowed_percent = 0.99;
    EXPECT_FALSE(compare_images(img.view(), ref.view(), o).passed);
    o = {};
    o.threshold = 2.0;
    EXPECT_TRUE(compare_images(img.view(), ref.view(), o).passed);
    o.threshold = 0.0;  // exact
    img = ref;
    EXPECT_TRUE(compare_images(img.view(), ref.view(), o).passed);
    img.pixels[3] = 0.999f;  // alpha counts like any channel
    EXPECT_FALSE(compare_images(img.view(), ref.view(), o).passed);
}

TEST(CompareImages, FractionalThresholdsForFloatImagesAndNaNs) {
    const RgbaImageF ref = flat(4, 4, 1.5f);  // above 1: float images keep such values
    RgbaImageF img = ref;
    img.pixels[0] = 1.5f + 1e-4f;  // 0.0255 steps
    CompareOptions o;
    o.threshold = 0.01;
    EXPECT_FALSE(compare_images(img.view(), ref.view(), o).passed);
    o.threshold = 0.03;
    EXPECT_TRUE(compare_images(img.view(), ref.view(), o).passed);
    img.pixels[0] = std::nanf("");
    const CompareResult r = compare_images(img.view(), ref.view(), o);
    EXPECT_FALSE(r.passed);
    EXPECT_TRUE(std::isinf(r.max_steps));
}

TEST(CompareImages, DifferentSizesDifferAndHaveNoDiffImage) {
    const RgbaImageF a = flat(4, 4, 0.5f), b = flat(4, 5, 0.5f);
    const CompareResult r = compare_images(a.view(), b.view(), {});
    EXPECT_FALSE(r.same_size);
    EXPECT_FALSE(r.passed);
    EXPECT_NE(describe(r, {}).find("4x4, the reference 4x5"), std::string::npos);
    EXPECT_TRUE(diff_image(a.view(), b.view(), {}).pixels.empty());
}

TEST(CompareImages, DiffImageMarksOffPixelsRed) {
    const RgbaImageF ref = flat(3, 1, 0.8f);
    RgbaImageF img = ref;
    img.pixels[4] = 0.0f;  // pixel 1: 204 steps off
    const RgbaImage d = diff_image(img.view(), ref.view(), {});
    ASSERT_EQ(d.width, 3u);
    EXPECT_EQ(d.pixel(1, 0)[0], 255);
    EXPECT_EQ(d.pixel(1, 0)[1], 0);
    EXPECT_EQ(d.pixel(0, 0)[0], d.pixel(0, 0)[1]);  // grey
    EXPECT_LT(d.pixel(0, 0)[0], 64);                 // dim
}

// A copy of an 8-bit RGB PNG with pixel (x, y) channel 0 changed by `delta`, written by libpng's
// simplified writer (not lambert's encoder).
void write_changed_copy(const fs::path& from, const fs::path& to, uint32_t x, uint32_t y, int delta) {
    png_image image{};
    image.version = PNG_IMAGE_VERSION;
    ASSERT_TRUE(png_image_begin_read_from_file(&image, from.c_str())) << image.message;
    image.format = PNG_FORMAT_RGB;
    std::vector<uint8_t> px(PNG_IMAGE_SIZE(image));
    ASSERT_TRUE(png_image_finish_read(&image, nullptr, px.data(), 0, nullptr)) << image.message;
    uint8_t& v = px[3 * (std::size_t(y) * image.width + x)];
    v = static_cast<uint8_t>(std::clamp(int(v) + delta, 0, 255));
    ASSERT_TRUE(png_image_write_to_file(&image, to.c_str(), 0, px.data(), 0, nullptr)) << image.message;
}

std::vector<uint8_t> rgb_of(const fs::path& p) {
    png_image image{};
    image.version = PNG_IMAGE_VERSION;
    if (!png_image_begin_read_from_file(&image, p.c_str())) return {};
    image.format = PNG_FORMAT_RGB;
    std::vector<uint8_t> px(PNG_IMAGE_SIZE(image));
    if (!png_image_finish_read(&image, nullptr, px.data(), 0, nullptr)) return {};
    return px;
}

class ReferenceImages : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() / ("lambert-ref-" + std::to_string(::getpid()));
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }
    std::string p(const std::string& name) const { return (dir_ / name).string(); }
    // The CI command a project would run: render the scene and compare it, no image written.
    test::CliResult render_against(const std::string& ref, const std::string& extra = "") const {
        return run_lambert("render '" + kRefDir + "/quads.json' --size 64x64 --validation --ref '" + ref + "' " + extra);
    }
    fs::path dir_;
};

TEST_F(ReferenceImages, RenderMatchesTheFormulasReferenceWithoutWritingAFile) {
    const auto cwd = fs::current_path();
    fs::current_path(dir_);
    const auto r = render_against(kRefDir + "/quads.png", "--ref-threshold 0");
    fs::current_path(cwd);
    EXPECT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("matches: largest channel difference 0 steps"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(dir_ / "lambert.png")) << "--ref without -o writes no image";
}

TEST_F(ReferenceImages, PassesOnItselfInEveryFormat) {
    for (const std::string out : {"self.png", "self16.png", "self.exr", "self32.exr"}) {
        const std::string depth = out == "self16.png" ? "--bit-depth 16" : out == "self32.exr" ? "--bit-depth 32" : "";
        ASSERT_EQ(run_lambert("render '" + kRefDir + "/quads.json' --size 64x64 -o '" + p(out) + "' " + depth).exit_code, 0);
        const auto r = render_against(p(out), depth + " --ref-threshold 0");
        EXPECT_EQ(r.exit_code, 0) << out << ": " << r.output;
        const auto d = run_lambert("diff '" + p(out) + "' '" + p(out) + "' --threshold 0");
        EXPECT_EQ(d.exit_code, 0) << out << ": " << d.output;
    }
    // -o and --ref together: the file is written and compared.
    const auto r = render_against(kRefDir + "/quads.png", "-o '" + p("both.png") + "'");
    EXPECT_EQ(r.exit_code, 0) << r.output;
    EXPECT_TRUE(fs::exists(p("both.png")));
}

TEST_F(ReferenceImages, OnePixelAboveTheThresholdFailsWithExit8AndADiff) {
    write_changed_copy(kRefDir + "/quads.png", p("one-step.png"), 20, 20, 1);   // within the threshold of 1
    write_changed_copy(kRefDir + "/quads.png", p("two-steps.png"), 20, 20, -2);  // above it
    EXPECT_EQ(render_against(p("one-step.png"), "--diff '" + p("d1.png") + "'").exit_code, 0);
    EXPECT_FALSE(fs::exists(p("d1.png"))) << "no diff image when the images match";

    const auto r = render_against(p("two-steps.png"), "--diff '" + p("diff.png") + "'");
    EXPECT_EQ(r.exit_code, 8) << r.output;
    EXPECT_NE(r.output.find("differs: largest channel difference 2 steps"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("at (20, 20); 1 of 4096 pixels"), std::string::npos) << r.output;
    const std::vector<uint8_t> diff = rgb_of(p("diff.png"));
    ASSERT_EQ(diff.size(), 64u * 64u * 3u);
    for (uint32_t y = 0; y < 64; ++y)
        for (uint32_t x = 0; x < 64; ++x) {
            const uint8_t* d = diff.data() + 3 * (y * 64 + x);
            if (x == 20 && y == 20) {
                EXPECT_GE(d[0], 128);
                EXPECT_EQ(d[1], 0);
            } else {
                ASSERT_EQ(d[0], d[1]) << "only the changed pixel is red: " << x << "," << y;
            }
        }
    // Allowed: 1 pixel of 4096 is 0.0244 %.
    EXPECT_EQ(render_against(p("two-steps.png"), "--ref-allowed 0.03").exit_code, 0);
    EXPECT_EQ(render_against(p("two-steps.png"), "--ref-threshold 2").exit_code, 0);
    // lambert diff says the same about the two files.
    const auto d = run_lambert("diff '" + p("two-steps.png") + "' '" + kRefDir + "/quads.png' --diff '" + p("d2.png") + "'");
    EXPECT_EQ(d.exit_code, 8) << d.output;
    EXPECT_EQ(rgb_of(p("d2.png")), diff);
}

TEST_F(ReferenceImages, UsageAndInputErrors) {
    EXPECT_EQ(render_against(kRefDir + "/quads.png", "--frames 3 -o '" + p("f.png") + "'").exit_code, 2);
    EXPECT_EQ(render_against(kRefDir + "/quads.png", "--diff '" + p("d.jpg") + "'").exit_code, 2);
    EXPECT_EQ(run_lambert("render --size 8x8 -o '" + p("x.png") + "' --diff '" + p("d.png") + "'").exit_code, 2);
    const auto missing = render_against(p("missing.png"));
    EXPECT_EQ(missing.exit_code, 3) << missing.output;
    EXPECT_NE(missing.output.find(p("missing.png")), std::string::npos) << missing.output;
    const auto other_size = run_lambert("render '" + kRefDir + "/quads.json' --size 32x32 --ref '" + kRefDir + "/quads.png'");
    EXPECT_EQ(other_size.exit_code, 8) << other_size.output;
    EXPECT_NE(other_size.output.find("the image is 32x32, the reference 64x64"), std::string::npos) << other_size.output;
    EXPECT_EQ(run_lambert("diff '" + kRefDir + "/quads.json' '" + kRefDir + "/quads.png'").exit_code, 3);
    EXPECT_EQ(run_lambert("diff '" + kRefDir + "/quads.png'").exit_code, 2);
    EXPECT_EQ(run_lambert("diff '" + kRefDir + "/quads.png' '" + kRefDir + "/quads.png' --threshold -1").exit_code, 2);
}

// Broken and hostile image files (tests/data/bad/image/, README.md there): each refused with exit
// 3, a message naming the file and the check that refused it, within the budgets.
TEST_F(ReferenceImages, BrokenImagesAreRefusedNamingTheFileAndTheReason) {
    const fs::path bad = std::string(LAMBERT_SOURCE_DIR) + "/tests/data/bad/image";
    const std::map<std::string, std::string> reason = {
        {"empty.png", "neither a PNG nor an OpenEXR file"},
        {"not-an-image.png", "neither a PNG nor an OpenEXR file"},
        {"truncated.png", "the file ends early"},
        {"bad-crc.png", "not a readable PNG"},
        {"huge-ihdr.png", "larger than the limit of 33554432 pixels"},
        {"wide-ihdr.png", "not a readable PNG"},
        {"short-idat.png", "not a readable PNG"},
        {"truncated.exr", "not a readable OpenEXR file"},
        {"exr-magic-only.exr", "the file ends early"},
        {"huge-window.exr", "larger than the limit"},
        {"big-window.exr", "larger than the limit"},
        {"inverted-window.exr", "empty or larger than the limit"},
        {"attribute-size-past-end.exr", "attribute 'pixelAspectRatio' claims 1879048192 bytes"},
        {"missing-line-order.exr", "lacks the required attribute 'lineOrder'"},
        {"subsampled-channel.exr", "channel 'B' is subsampled"},
        {"chunk-size-past-end.exr", "chunk 0 claims 2147483392 bytes"},
        {"tiled.exr", "a tiled image"},
    };
    int files = 0;
    for (const auto& e : fs::directory_iterator(bad)) {
        if (e.path().extension() == ".md") continue;
        ++files;
        const auto r = run_lambert("diff '" + e.path().string() + "' '" + kRefDir + "/quads.png'");
        EXPECT_EQ(r.exit_code, 3) << e.path() << ": " << r.output;
        EXPECT_NE(r.output.find(e.path().string()), std::string::npos) << r.output;
        const auto it = reason.find(e.path().filename().string());
        ASSERT_NE(it, reason.end()) << e.path() << " has no expected reason here";
        EXPECT_NE(r.output.find(it->second), std::string::npos) << e.path() << ": " << r.output;
    }
    EXPECT_EQ(files, int(reason.size()));
}

// 16-bit samples as stored: a PNG written by libpng's own writer (linear 16-bit RGB), read back
// as v / 65535 with no gamma applied.
TEST_F(ReferenceImages, SixteenBitSamplesAreReadAsStored) {
    png_image image{};
    image.version = PNG_IMAGE_VERSION;
    image.width = 3;
    image.height = 1;
    image.format = PNG_FORMAT_LINEAR_RGB;
    const uint16_t samples[9] = {0x1234, 0xfedc, 0, 65535, 1, 0x8000, 0x00ff, 0xff00, 42};
    ASSERT_TRUE(png_image_write_to_file(&image, p("s16.png").c_str(), 0, samples, 0, nullptr)) << image.message;
    const DecodedImage d = read_image(p("s16.png"));
    EXPECT_EQ(d.kind, "PNG 16-bit RGB");
    for (int i = 0; i < 9; ++i) EXPECT_FLOAT_EQ(d.pixels.pixels[std::size_t(4 * (i / 3) + i % 3)], float(samples[i] / 65535.0)) << i;
    EXPECT_FLOAT_EQ(d.pixels.pixels[3], 1.0f);  // no alpha: opaque
}

// Earlier findings of fuzz_image (tests/data/fuzz-regressions/image): refused as not readable (in
// the sanitizer build: with no leak or other report).
TEST(ImageRead, FuzzRegressionsAreRefused) {
    const fs::path dir = std::string(LAMBERT_SOURCE_DIR) + "/tests/data/fuzz-regressions/image";
    int files = 0;
    for (const auto& e : fs::directory_iterator(dir)) {
        ++files;
        std::ifstream in(e.path(), std::ios::binary);
        const std::vector<uint8_t> bytes{std::istreambuf_iterator<char>(in), {}};
        try {
            decode_image(bytes, e.path().filename().string());
            ADD_FAILURE() << e.path() << " decoded";
        } catch (const ImageReadError& err) {
            EXPECT_NE(std::string(err.what()).find("not a readable"), std::string::npos) << err.what();
        }
    }
    EXPECT_GE(files, 1);
}

TEST(ImageRead, BudgetsAreCheckedBeforeThePixels) {
    const fs::path huge = std::string(LAMBERT_SOURCE_DIR) + "/tests/data/bad/image/huge-ihdr.png";
    std::ifstream in(huge, std::ios::binary);
    const std::vector<uint8_t> bytes{std::istreambuf_iterator<char>(in), {}};
    try {
        decode_image(bytes, "huge-ihdr.png");
        FAIL() << "accepted";
    } catch (const ImageReadError& e) {
        EXPECT_NE(std::string(e.what()).find("huge-ihdr.png"), std::string::npos) << e.what();
    }
    ImageReadLimits small;
    small.max_pixels = 100;  // the formula's reference is 64x64
    EXPECT_THROW(read_image(kRefDir + "/quads.png", small), ImageReadError);
    small.max_bytes = 10;
    small.max_pixels = 1 << 20;
    EXPECT_THROW(read_image(kRefDir + "/quads.png", small), ImageReadError);
    const DecodedImage ok = read_image(kRefDir + "/quads.png");
    EXPECT_EQ(ok.kind, "PNG 8-bit RGB");
    EXPECT_EQ(ok.pixels.width, 64u);
    EXPECT_FLOAT_EQ(ok.pixels.pixel(0, 0)[1], 102.0f / 255.0f);  // the background's 0.4
    EXPECT_FLOAT_EQ(ok.pixels.pixel(0, 0)[3], 1.0f);
}

}  // namespace
}  // namespace lambert
