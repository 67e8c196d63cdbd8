#include "image/image_read.hpp"

#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <memory>
#include <vector>

#include <png.h>

#include "image/exr_io.hpp"
#include "image/png_memory.hpp"

namespace lambert {
namespace {


[[noreturn]] void on_error(png_structp png, png_const_charp message) {
    auto* text = static_cast<std::string*>(png_get_error_ptr(png));
    try {
        *text = message;
    } catch (...) {  // out of memory: the message is lost, the failure is not
    }
    png_longjmp(png, 1);
}

void on_warning(png_structp, png_const_charp) {}

// The libpng part, apart so that nothing with a destructor lives across its setjmp. Fills `out`
// and `kind`; returns false with `error` set on failure.
bool decode_png(const PngMemorySource& source, const ImageReadLimits& limits, RgbaImageF& out, char (&kind_buf)[32],
                std::string& error) {
    PngMemorySource reader = source;
    png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &error, on_error, on_warning);
    if (!png) {
        error = "out of memory";
        return false;
    }
    png_infop info = png_create_info_struct(png);
    // Owned here, raw: a longjmp out of libpng must not skip a destructor (nothing with one lives
    // in this frame between setjmp and the end). volatile: they are assigned after setjmp, and a
    // non-volatile local changed there is indeterminate once longjmp returns to it (the fuzzer
    // found the leak that caused: tests/data/fuzz-regressions/image/).
    uint8_t* volatile pixels = nullptr;
    png_bytep* volatile rows = nullptr;
    if (setjmp(png_jmpbuf(png))) {
        delete[] pixels;
        delete[] rows;
        png_destroy_read_struct(&png, &info, nullptr);
        return false;
    }
    if (!info) png_error(png, "out of memory");
    png_set_read_fn(png, &reader, png_read_from_memory);
    png_set_user_limits(png, limits.max_side, limits.max_side);
    png_set_chunk_cache_max(png, 1000);             // ancillary chunks kept, at most
    png_set_chunk_malloc_max(png, 16u << 20);       // bytes of any one ancillary chunk
    png_read_info(png, info);
    const uint32_t w = png_get_image_width(png, info), h = png_get_image_height(png, info);
    if (uint64_t(w) * h > limits.max_pixels) {
        char message[128];
        std::snprintf(message, sizeof message, "image %ux%u is larger than the limit of %llu pixels", w, h,
                      static_cast<unsigned long long>(limits.max_pixels));
        png_error(png, message);
    }
    const int depth = png_get_bit_depth(png, info), colour = png_get_color_type(png, info);
    const bool has_alpha = (colour & PNG_COLOR_MASK_ALPHA) != 0 || png_get_valid(png, info, PNG_INFO_tRNS) != 0;
    const bool grey = (colour & PNG_COLOR_MASK_COLOR) == 0;
    std::snprintf(kind_buf, sizeof kind_buf, "PNG %s-bit %s%s", depth == 16 ? "16" : "8", grey ? "grey" : "RGB",
                  has_alpha ? "A" : "");
    png_set_expand(png);  // palette to RGB, grey below 8 bits to 8, tRNS to alpha
    if (grey) png_set_gray_to_rgb(png);
    if (!has_alpha) png_set_add_alpha(png, depth == 16 ? 0xffff : 0xff, PNG_FILLER_AFTER);
    png_set_interlace_handling(png);
    png_read_update_info(png, info);
    const std::size_t row_bytes = png_get_rowbytes(png, info);
    const std::size_t bytes_per_sample = depth == 16 ? 2 : 1;
    if (row_bytes != 4 * bytes_per_sample * w) png_error(png, "unexpected row layout after expansion");
    pixels = new uint8_t[row_bytes * h];
    rows = new png_bytep[h];
    for (uint32_t y = 0; y < h; ++y) rows[y] = pixels + y * row_bytes;
    png_read_image(png, rows);
    png_read_end(png, nullptr);
    png_destroy_read_struct(&png, &info, nullptr);
    delete[] rows;
    // Past libpng: ordinary C++ from here on.
    std::unique_ptr<uint8_t[]> owned(pixels);
    out.width = w;
    out.height = h;
    out.pixels.resize(4 * std::size_t(w) * h);
    for (std::size_t i = 0; i < out.pixels.size(); ++i)
        out.pixels[i] = depth == 16 ? float((uint32_t(pixels[2 * i]) << 8 | pixels[2 * i + 1]) / 65535.0)
                                    : float(pixels[i] / 255.0);
    return true;
}

}  // namespace

DecodedImage decode_image(std::span<const uint8_t> bytes, const std::string& name, const ImageReadLimits& limits) {
    static constexpr uint8_t kPng[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    DecodedImage d;
    if (bytes.size() >= 8 && std::memcmp(bytes.data(), kPng, 8) == 0) {
        std::string error;
        char kind[32] = "PNG";
        if (!decode_png(PngMemorySource{bytes}, limits, d.pixels, kind, error))
            throw ImageReadError(name + ": not a readable PNG: " + error);
        d.kind = kind;
        return d;
    }
    if (is_exr(bytes)) {
        try {
            d.pixels = decode_exr(bytes, name, std::min<uint64_t>(limits.max_pixels, uint64_t(limits.max_side) * limits.max_side));
        } catch (const std::runtime_error& e) {
            throw ImageReadError(e.what());
        }
        d.kind = "OpenEXR";
        return d;
    }
    throw ImageReadError(name + ": neither a PNG nor an OpenEXR file (lambert compares .png and .exr images)");
}

DecodedImage read_image(const std::filesystem::path& path, const ImageReadLimits& limits) {
    std::ifstream in(path, std::ios::binary);
    std::error_code ec;
    if (!in || std::filesystem::is_directory(path, ec))
        throw ImageReadError("cannot read " + path.string() + ": " +
                             (std::filesystem::is_directory(path, ec) ? "it is a folder" : std::strerror(errno)));
    std::vector<uint8_t> bytes;
    constexpr std::size_t kChunk = std::size_t(1) << 20;
    while (in) {
        const std::size_t at = bytes.size();
        if (at > limits.max_bytes)
            throw ImageReadError(path.string() + ": larger than the limit of " + std::to_string(limits.max_bytes) + " bytes");
        bytes.resize(at + kChunk);
        in.read(reinterpret_cast<char*>(bytes.data() + at), std::streamsize(kChunk));
        bytes.resize(at + std::size_t(in.gcount()));
    }
    if (bytes.size() > limits.max_bytes)
        throw ImageReadError(path.string() + ": larger than the limit of " + std::to_string(limits.max_bytes) + " bytes");
    return decode_image(bytes, path.string(), limits);
}

}  // namespace lambert
