// The zlib stream of every PNG (src/image/zlib_deflate.cpp) against zlib's inflate, and its bytes
// against themselves with igzip's state at other addresses: they must not depend on where it
// lives (docs/reliability.md#determinism).
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <random>
#include <vector>

#include <zlib.h>

#include "image/zlib_deflate.hpp"

namespace lambert {
namespace {

// The stream of `data` fed in pieces of `piece` bytes, igzip's state at `state` (nullptr: heap).
std::vector<uint8_t> deflate(const std::vector<uint8_t>& data, std::size_t piece, void* state = nullptr,
                             std::size_t out_bytes = std::size_t(1) << 20) {
    std::vector<uint8_t> out;
    ZlibDeflater d([&](const uint8_t* p, std::size_t n) { out.insert(out.end(), p, p + n); }, out_bytes, state);
    std::size_t at = 0;
    do {
        const std::size_t n = std::min(piece, data.size() - at);
        d.feed(data.data() + at, n, at + n == data.size());
        at += n;
    } while (at < data.size());
    return out;
}

std::vector<uint8_t> inflate(const std::vector<uint8_t>& z, std::size_t size) {
    std::vector<uint8_t> back(size + 1);
    uLongf n = back.size();
    EXPECT_EQ(uncompress(back.data(), &n, z.data(), z.size()), Z_OK);
    back.resize(n);
    return back;
}

TEST(ZlibDeflate, InflatesToTheInputForEverySplit) {
    std::mt19937 rng(7);
    for (const std::size_t size : {0u, 1u, 3u, 7u, 8u, 9u, 16u, 17u, 300u, 70000u}) {
        std::vector<uint8_t> data(size);
        for (auto& b : data) b = rng() % 4 == 0 ? uint8_t(rng()) : 0;  // runs and noise
        for (const std::size_t piece : {std::size_t(1), std::size_t(3), std::size_t(8), std::size_t(4096), size + 1}) {
            if (piece == 1 && size > 300) continue;  // a byte a call is slow and says nothing new there
            const std::vector<uint8_t> z = deflate(data, piece);
            EXPECT_EQ(inflate(z, size), data) << size << " bytes fed " << piece << " at a time";
            // out_bytes 64: the output is handed out in many pieces; the same stream.
            EXPECT_EQ(deflate(data, piece, nullptr, 64), z) << size << " bytes fed " << piece << " at a time";
        }
    }
}

// CRC-32C (the SSE4.2 crc32 instruction) of a 32-bit value, from 0, no final inversion: the hash
// igzip's level-1 body gives four bytes (compute_hash in igzip/huffman.asm).
uint32_t igzip_hash(uint32_t v) {
    uint32_t crc = 0;
    for (int i = 0; i < 4; ++i) {
        crc ^= (v >> (8 * i)) & 0xffu;
        for (int k = 0; k < 8; ++k) crc = (crc >> 1) ^ ((crc & 1u) ? 0x82F63B78u : 0u);
    }
    return crc;
}
constexpr uint32_t kHashMask = 8191;  // igzip's level-1 hash table at this input size
uint32_t bucket_of_bytes(const uint8_t* p) {
    uint32_t v;
    std::memcpy(&v, p, 4);
    return igzip_hash(v) & kHashMask;
}
// The bucket into which ISA-L 2.30's level-1 body puts a new stream's third byte: hashed from
// the address of the isal_zstream (its register rcx), shifted by 16, not from the input.
uint32_t address_bucket(const void* state) {
    return igzip_hash(static_cast<uint32_t>(reinterpret_cast<uintptr_t>(state) >> 16)) & kHashMask;
}

// An input built so that igzip's choice depends on that bucket: four bytes Y hashing to it, at
// the start and again at byte 300, zeros elsewhere, and no other four bytes before 300 hashing
// to it. Where the bucket holds position 0 (as it must), the second Y is a match; where the
// third byte's position was put there, it is not. The same bytes for every state address is
// therefore the property that fails without the fix.
TEST(ZlibDeflate, BytesDoNotDependOnWhereTheStateLives) {
    constexpr std::size_t kStep = std::size_t(1) << 16;  // the address bits igzip hashed start at 16
    const std::size_t state_bytes = ZlibDeflater::state_bytes(), align = ZlibDeflater::state_align();
    std::vector<uint8_t> arena(4 * kStep + state_bytes + align);
    const auto at = [&](std::size_t k) {
        const uintptr_t base = (reinterpret_cast<uintptr_t>(arena.data()) + align - 1) / align * align;
        return reinterpret_cast<void*>(base + k * kStep);
    };
    const uint8_t zeros[4] = {0, 0, 0, 0};
    std::size_t first = 0;  // a state address whose bucket is not that of the zeros
    while (address_bucket(at(first)) == bucket_of_bytes(zeros)) ++first;
    const uint32_t target = address_bucket(at(first));
    std::size_t other = first + 1;
    while (address_bucket(at(other)) == target) ++other;
    ASSERT_LT(other, 4u);

    constexpr std::size_t kSize = 16384, kSecond = 300;
    std::vector<uint8_t> data;
    for (uint32_t seed = 1;; ++seed) {
        ASSERT_LT(seed, 1u << 24) << "no four bytes hash to bucket " << target;
        uint32_t y = seed * 0x9E3779B9u;
        uint8_t yb[4];
        std::memcpy(yb, &y, 4);
        if (yb[0] == 0 || yb[0] == yb[1] || yb[0] == yb[2] || yb[1] == yb[2] || yb[2] == yb[3]) continue;
        if ((igzip_hash(y) & kHashMask) != target) continue;
        data.assign(kSize, 0);
        std::memcpy(data.data(), yb, 4);
        std::memcpy(data.data() + kSecond, yb, 4);
        bool clean = true;  // no other window before the second Y lands in the target bucket
        for (std::size_t i = 1; i < kSecond + 4 && clean; ++i)
            if (i != kSecond && bucket_of_bytes(data.data() + i) == target) clean = false;
        if (clean) break;
    }

    const std::vector<uint8_t> heap = deflate(data, kSize);
    EXPECT_EQ(inflate(heap, kSize), data);
    EXPECT_EQ(deflate(data, kSize, at(first)), heap) << "state at bucket " << target;
    EXPECT_EQ(deflate(data, kSize, at(other)), heap) << "state at bucket " << address_bucket(at(other));
    EXPECT_EQ(deflate(data, 100, at(first)), deflate(data, 100, at(other))) << "fed 100 bytes at a time";
}

}  // namespace
}  // namespace lambert
