#include "image/png_encode.hpp"

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstring>
#include <functional>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include <zlib.h>

#include "image/zlib_deflate.hpp"

namespace lambert {
namespace {

constexpr std::size_t kIdatBytes = std::size_t(1) << 20;   // compressed bytes per IDAT chunk, at most
constexpr std::size_t kBlockBytes = std::size_t(1) << 18;  // filtered bytes handed to igzip per call
constexpr uint32_t kCancelRows = 64;

void put_u32(uint8_t* p, uint32_t v) {
    p[0] = uint8_t(v >> 24);
    p[1] = uint8_t(v >> 16);
    p[2] = uint8_t(v >> 8);
    p[3] = uint8_t(v);
}

// Chunks out to a FILE: length, type, data, CRC-32 of type + data (PNG spec, section 5.3).
class ChunkWriter {
public:
    explicit ChunkWriter(std::FILE* f) : f_(f) {}
    void raw(const void* data, std::size_t n) {
        errno = 0;  // a short write that sets no errno must not report an older one
        if (n != 0 && std::fwrite(data, 1, n, f_) != n)
            throw PngEncodeError(errno != 0 ? std::strerror(errno) : "write failed");
    }
    void chunk(const char (&type)[5], const uint8_t* data, std::size_t n) {
        std::array<uint8_t, 8> head{};
        put_u32(head.data(), static_cast<uint32_t>(n));
        std::memcpy(head.data() + 4, type, 4);
        uLong crc = crc32_z(0, head.data() + 4, 4);
        if (n != 0) crc = crc32_z(crc, data, n);
        std::array<uint8_t, 4> tail{};
        put_u32(tail.data(), static_cast<uint32_t>(crc));
        raw(head.data(), head.size());
        raw(data, n);
        raw(tail.data(), tail.size());
    }

private:
    std::FILE* f_;
};

// Row y as filter byte 2 (Up) followed by its RGB differences to the row above (`up`, all
// zero above the first row). The subtraction runs over whole RGBA rows into `diff` so that it
// vectorizes; dropping the alpha bytes then copies 4 bytes a pixel, each copy's fourth byte
// overwritten by the next pixel (the last pixel is copied by 3 bytes). 0.8 ms at 1080p against
// 2.2 ms for a per-channel loop (measured with GCC 12 -O3).
void filter_row_up(const uint8_t* __restrict cur, const uint8_t* __restrict up, uint32_t width,
                   uint8_t* __restrict diff, uint8_t* __restrict out) {
    const std::size_t n = 4 * std::size_t(width);
    for (std::size_t i = 0; i < n; ++i) diff[i] = static_cast<uint8_t>(cur[i] - up[i]);
    out[0] = 2;
    uint8_t* rgb = out + 1;
    for (uint32_t x = 0; x + 1 < width; ++x) std::memcpy(rgb + 3 * std::size_t(x), diff + 4 * std::size_t(x), 4);
    std::memcpy(rgb + 3 * std::size_t(width - 1), diff + 4 * std::size_t(width - 1), 3);
}

void check_size(uint32_t width, uint32_t height) {
    constexpr uint32_t kMax = uint32_t(std::numeric_limits<int32_t>::max());
    if (width == 0 || height == 0 || width > kMax || height > kMax)
        throw PngEncodeError("image size " + std::to_string(width) + "x" + std::to_string(height) +
                             " cannot be stored in a PNG");
}

// The container and the compression shared by every layout: signature, IHDR, the filtered rows
// (`filter(y, dst)` writes row y's filter byte and filtered bytes, `row_bytes` in all), IEND.
EncodeOutcome encode_filtered(std::FILE* out, uint32_t width, uint32_t height, uint8_t bit_depth, uint8_t colour_type,
                              std::size_t row_bytes, const std::function<void(uint32_t, uint8_t*)>& filter,
                              const std::function<bool()>& cancel) {
    check_size(width, height);
    ChunkWriter writer(out);
    static constexpr uint8_t kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    writer.raw(kSignature, sizeof kSignature);
    std::array<uint8_t, 13> ihdr{};
    put_u32(ihdr.data(), width);
    put_u32(ihdr.data() + 4, height);
    ihdr[8] = bit_depth;
    ihdr[9] = colour_type;  // 2: truecolour (RGB), 6: truecolour with alpha (RGBA)
    // [10] compression 0 (deflate), [11] filter method 0, [12] interlace 0 (none): all zero
    writer.chunk("IHDR", ihdr.data(), ihdr.size());

    const uint32_t rows_per_block = static_cast<uint32_t>(std::max<std::size_t>(1, kBlockBytes / row_bytes));
    // igzip reads nothing past the bytes it is given (checked with a guard page right after
    // them), so the block needs no padding; its bytes are a function of the image.
    std::vector<uint8_t> block(row_bytes * rows_per_block);
    ZlibDeflater deflater([&](const uint8_t* data, std::size_t n) { writer.chunk("IDAT", data, n); }, kIdatBytes);
    uint32_t in_block = 0;
    for (uint32_t y = 0; y < height; ++y) {
        if (cancel && y % kCancelRows == 0 && cancel()) return EncodeOutcome::cancelled;
        filter(y, block.data() + in_block * row_bytes);
        const bool last = y + 1 == height;
        if (++in_block == rows_per_block || last) {
            try {
                deflater.feed(block.data(), in_block * row_bytes, last);
            } catch (const ZlibDeflateError& e) {
                throw PngEncodeError(e.what());
            }
            in_block = 0;
        }
    }
    writer.chunk("IEND", nullptr, 0);
    return EncodeOutcome::complete;
}

// Filter type 2 (Up) over rows of raw bytes that `raw(y, dst)` produces (`n` bytes a row).
class UpFilter {
public:
    static constexpr uint8_t kUp = 2;  // PNG filter type
    UpFilter(std::size_t n, std::function<void(uint32_t, uint8_t*)> raw)
        : n_(n), raw_(std::move(raw)), cur_(n), prev_(n, 0) {}
    void operator()(uint32_t y, uint8_t* out) {
        raw_(y, cur_.data());
        out[0] = kUp;
        for (std::size_t i = 0; i < n_; ++i) out[1 + i] = static_cast<uint8_t>(cur_[i] - prev_[i]);
        std::swap(cur_, prev_);
    }

private:
    std::size_t n_;
    std::function<void(uint32_t, uint8_t*)> raw_;
    std::vector<uint8_t> cur_, prev_;
};

}  // namespace

EncodeOutcome encode_png(std::FILE* out, const ImageView8& image, const std::function<bool()>& cancel) {
    check_size(image.width, image.height);
    std::vector<uint8_t> diff(4 * std::size_t(image.width)), zero_row(4 * std::size_t(image.width), 0);
    const auto filter = [&](uint32_t y, uint8_t* dst) {
        const uint8_t* row = image.data + y * image.row_pitch;
        const uint8_t* up = y == 0 ? zero_row.data() : row - image.row_pitch;
        filter_row_up(row, up, image.width, diff.data(), dst);
    };
    return encode_filtered(out, image.width, image.height, 8, 2, 1 + 3 * std::size_t(image.width), filter, cancel);
}

EncodeOutcome encode_png_rows(std::FILE* out, const PngRows& rows, const std::function<bool()>& cancel) {
    if (rows.bit_depth != 8 && rows.bit_depth != 16) throw PngEncodeError("PNG bit depth must be 8 or 16");
    if (rows.channels != 3 && rows.channels != 4) throw PngEncodeError("PNG rows must be RGB or RGBA");
    check_size(rows.width, rows.height);
    const std::size_t n = std::size_t(rows.width) * rows.channels * (rows.bit_depth / 8);
    UpFilter filter(n, rows.row);
    return encode_filtered(out, rows.width, rows.height, rows.bit_depth, rows.channels == 4 ? 6 : 2, 1 + n,
                           std::ref(filter), cancel);
}

}  // namespace lambert
