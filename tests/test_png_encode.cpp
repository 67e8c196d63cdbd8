// The PNG writer (src/image/png_encode.cpp) against an independent reader: libpng decodes every
// file, checking each chunk's CRC and the zlib stream's Adler-32, and the pixels must come back
// exactly. The chunk layout is parsed here by hand from the PNG specification.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <string>
#include <vector>

#include "image/png_encode.hpp"
#include "image/png_io.hpp"

namespace lambert {
namespace {

struct Chunk {
    std::string type;
    uint32_t length = 0;
};

uint32_t be32(const uint8_t* p) { return uint32_t(p[0]) << 24 | uint32_t(p[1]) << 16 | uint32_t(p[2]) << 8 | p[3]; }

std::vector<uint8_t> slurp(const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), {}};
}

std::vector<Chunk> chunks_of(const std::vector<uint8_t>& file) {
    static const uint8_t kSig[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    EXPECT_GE(file.size(), 8u);
    EXPECT_EQ(std::memcmp(file.data(), kSig, 8), 0) << "PNG signature";
    std::vector<Chunk> out;
    std::size_t at = 8;
    while (at + 12 <= file.size()) {
        const uint32_t n = be32(file.data() + at);
        out.push_back({std::string(reinterpret_cast<const char*>(file.data() + at + 4), 4), n});
        at += 12 + std::size_t(n);
    }
    EXPECT_EQ(at, file.size()) << "chunks must end exactly at the end of the file";
    return out;
}

class PngEncode : public ::testing::Test {
protected:
    std::filesystem::path dir_ = std::filesystem::temp_directory_path() /
                                 ("lambert-png-" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "-" +
                                  ::testing::UnitTest::GetInstance()->current_test_info()->name());
    void SetUp() override { std::filesystem::create_directories(dir_); }
    void TearDown() override { std::filesystem::remove_all(dir_); }

    // Writes `img` viewed with `pitch` bytes a row (padding filled with junk that must not
    // leak into the file) and checks that libpng reads back the same RGB and opaque alpha.
    std::vector<Chunk> round_trip(uint32_t w, uint32_t h, std::size_t pitch, std::mt19937& rng, bool smooth) {
        std::vector<uint8_t> mem(pitch * h);
        for (uint32_t y = 0; y < h; ++y)
            for (std::size_t i = 0; i < pitch; ++i)
                mem[y * pitch + i] = smooth && i < 4 * std::size_t(w) ? uint8_t((i / 4 + y * (i % 4 + 1)) & 0xff)
                                                                       : uint8_t(rng());
        const ImageView8 view{mem.data(), w, h, pitch};
        const std::filesystem::path p = dir_ / "out.png";
        write_png(p, view);
        const RgbaImage back = read_png(p);
        EXPECT_EQ(back.width, w);
        EXPECT_EQ(back.height, h);
        std::size_t wrong = 0;
        for (uint32_t y = 0; y < h && back.width == w && back.height == h; ++y)
            for (uint32_t x = 0; x < w; ++x) {
                const uint8_t* a = view.pixel(x, y);
                const uint8_t* b = back.pixel(x, y);
                wrong += (a[0] != b[0] || a[1] != b[1] || a[2] != b[2] || b[3] != 255) ? 1 : 0;
            }
        EXPECT_EQ(wrong, 0u) << w << "x" << h << " pitch " << pitch;
        return chunks_of(slurp(p));
    }
};

TEST_F(PngEncode, SizesRoundTripExactly) {
    std::mt19937 rng(7);
    for (const auto& [w, h] : std::vector<std::pair<uint32_t, uint32_t>>{{1, 1}, {1, 300}, {300, 1}, {7, 3}, {257, 129}}) {
        round_trip(w, h, 4 * std::size_t(w), rng, false);
        round_trip(w, h, 4 * std::size_t(w) + 12, rng, true);  // padded rows, as a mapped Vulkan buffer has
    }
}

TEST_F(PngEncode, LayoutIsSignatureIhdrIdatsIend) {
    std::mt19937 rng(11);
    const std::vector<Chunk> c = round_trip(64, 32, 256, rng, true);
    ASSERT_GE(c.size(), 3u);
    EXPECT_EQ(c.front().type, "IHDR");
    EXPECT_EQ(c.front().length, 13u);
    EXPECT_EQ(c.back().type, "IEND");
    EXPECT_EQ(c.back().length, 0u);
    for (std::size_t i = 1; i + 1 < c.size(); ++i) EXPECT_EQ(c[i].type, "IDAT");
    const std::vector<uint8_t> file = slurp(dir_ / "out.png");
    // IHDR: 64 x 32, depth 8, colour type 2 (RGB), compression/filter/interlace 0.
    EXPECT_EQ(be32(file.data() + 16), 64u);
    EXPECT_EQ(be32(file.data() + 20), 32u);
    EXPECT_EQ(file[24], 8);
    EXPECT_EQ(file[25], 2);
    EXPECT_EQ(file[26] | file[27] | file[28], 0);
}

// Noise does not compress: a 1920x1080 frame of it is ~6 MB of deflate output, so it must be
// cut into several IDAT chunks of at most 1 MiB each, and still decode exactly.
TEST_F(PngEncode, IncompressibleFrameSpansSeveralIdatChunks) {
    std::mt19937 rng(13);
    const std::vector<Chunk> c = round_trip(1920, 1080, 4 * 1920, rng, false);
    std::size_t idats = 0;
    for (const Chunk& k : c)
        if (k.type == "IDAT") {
            ++idats;
            EXPECT_LE(k.length, 1u << 20);
        }
    EXPECT_GE(idats, 6u);
}

TEST_F(PngEncode, CancelStopsBetweenRows) {
    std::vector<uint8_t> mem(4 * 16 * 256, 100);
    const ImageView8 view{mem.data(), 16, 256, 64};
    std::FILE* f = std::tmpfile();
    ASSERT_NE(f, nullptr);
    int polls = 0;
    EXPECT_EQ(encode_png(f, view, [&] { return ++polls == 3; }), EncodeOutcome::cancelled);
    EXPECT_EQ(polls, 3);  // rows 0, 64, 128: polled every 64 rows, stopped at once
    std::fclose(f);
}

TEST_F(PngEncode, WriteFailureNamesTheReason) {
    std::FILE* f = std::fopen("/dev/full", "wb");
    if (!f) GTEST_SKIP() << "/dev/full is not available";
    std::mt19937 rng(17);
    std::vector<uint8_t> mem(4 * 512 * 512);
    for (uint8_t& b : mem) b = uint8_t(rng());  // ~800 KB of output: far more than stdio buffers
    const ImageView8 view{mem.data(), 512, 512, 4 * 512};
    try {
        encode_png(f, view);
        std::fflush(f);
        ADD_FAILURE() << "writing to /dev/full did not fail";
    } catch (const PngEncodeError& e) {
        EXPECT_NE(std::string(e.what()).find("No space left on device"), std::string::npos) << e.what();
    }
    std::fclose(f);
}

TEST_F(PngEncode, EmptyImageIsRefused) {
    const ImageView8 view{nullptr, 0, 10, 0};
    std::FILE* f = std::tmpfile();
    ASSERT_NE(f, nullptr);
    EXPECT_THROW(encode_png(f, view), PngEncodeError);
    std::fclose(f);
}

}  // namespace
}  // namespace lambert
