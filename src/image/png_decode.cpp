#include "image/png_decode.hpp"

#include <csetjmp>
#include <cstdio>
#include <cstring>

#include <png.h>

#include "image/png_memory.hpp"

namespace lambert {
namespace {

[[noreturn]] void on_error(png_structp png, png_const_charp message) {
    auto* text = static_cast<char*>(png_get_error_ptr(png));
    std::snprintf(text, 160, "%s", message);
    png_longjmp(png, 1);
}

void on_warning(png_structp, png_const_charp) {}

struct Raw {
    uint8_t* pixels = nullptr;  // new[]
    uint32_t width = 0, height = 0;
    int depth = 8, colour = 0;
    bool alpha = false;
};

// libpng apart, so that nothing with a destructor lives across its setjmp. The pixel and row
// blocks are raw and volatile: they are assigned after setjmp, and a non-volatile local changed
// there is indeterminate once longjmp returns to it (the fuzzer found the leak that caused:
// tests/data/fuzz-regressions/image/).
bool decode_raw(std::span<const uint8_t> bytes, bool keep_16bit, PngSizeCheck check, const void* context, Raw& out,
                char (&error)[160]) {
    PngMemorySource reader{bytes};
    png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, error, on_error, on_warning);
    if (!png) {
        std::snprintf(error, sizeof error, "out of memory");
        return false;
    }
    png_infop info = png_create_info_struct(png);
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
    // libpng's own size limit above the caller's, so that the caller's check, with its message, decides.
    png_set_user_limits(png, 0x7fffffff, 0x7fffffff);
    png_set_chunk_cache_max(png, 1000);        // ancillary chunks kept, at most
    png_set_chunk_malloc_max(png, 16u << 20);  // bytes of any one ancillary chunk
    png_read_info(png, info);
    const uint32_t w = png_get_image_width(png, info), h = png_get_image_height(png, info);
    char why[160] = "refused";
    if (!check(context, w, h, why)) png_error(png, why);
    const int depth = png_get_bit_depth(png, info), colour = png_get_color_type(png, info);
    const bool alpha = (colour & PNG_COLOR_MASK_ALPHA) != 0 || png_get_valid(png, info, PNG_INFO_tRNS) != 0;
    const bool wide = depth == 16 && keep_16bit;
    png_set_expand(png);  // palette to RGB, grey below 8 bits to 8, tRNS to alpha
    if (!keep_16bit) png_set_scale_16(png);
    if ((colour & PNG_COLOR_MASK_COLOR) == 0) png_set_gray_to_rgb(png);
    if (!alpha) png_set_add_alpha(png, wide ? 0xffff : 0xff, PNG_FILLER_AFTER);
    png_set_interlace_handling(png);
    png_read_update_info(png, info);
    const std::size_t row_bytes = 4 * std::size_t(w) * (wide ? 2 : 1);
    if (png_get_rowbytes(png, info) != row_bytes) png_error(png, "unexpected row layout after expansion");
    pixels = new uint8_t[row_bytes * h];
    rows = new png_bytep[h];
    for (uint32_t y = 0; y < h; ++y) rows[y] = pixels + row_bytes * y;
    png_read_image(png, rows);
    png_read_end(png, nullptr);
    png_destroy_read_struct(&png, &info, nullptr);
    delete[] rows;
    out.pixels = pixels;
    out.width = w;
    out.height = h;
    out.depth = depth;
    out.colour = colour;
    out.alpha = alpha;
    return true;
}

}  // namespace

bool decode_png(std::span<const uint8_t> bytes, bool keep_16bit, PngSizeCheck check, const void* context, PngPixels& out,
                char (&error)[160]) {
    Raw raw;
    if (!decode_raw(bytes, keep_16bit, check, context, raw, error)) return false;
    out.data.reset(raw.pixels);
    out.width = raw.width;
    out.height = raw.height;
    out.file_depth = raw.depth;
    out.bytes_per_sample = raw.depth == 16 && keep_16bit ? 2 : 1;
    out.grey = (raw.colour & PNG_COLOR_MASK_COLOR) == 0;
    out.alpha = raw.alpha;
    return true;
}

}  // namespace lambert
