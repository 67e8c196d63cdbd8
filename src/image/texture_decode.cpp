#include "image/texture_decode.hpp"

#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <memory>

#include <jpeglib.h>

#include "image/png_decode.hpp"

namespace lambert {
namespace {

// ---- shared ----

// The budget check on a header's claim, before anything of that size exists.
bool within(const TextureLimits& limits, uint32_t w, uint32_t h, char (&why)[160]) {
    if (w == 0 || h == 0) {
        std::snprintf(why, sizeof why, "claims %ux%u pixels: an image has at least one", w, h);
        return false;
    }
    if (w > limits.max_side || h > limits.max_side || uint64_t(w) * h > limits.max_pixels) {
        std::snprintf(why, sizeof why, "claims %ux%u pixels, more than the texture limit (%u on a side, %llu pixels)", w,
                      h, limits.max_side, static_cast<unsigned long long>(limits.max_pixels));
        return false;
    }
    return true;
}

// ---- PNG: image/png_decode.hpp ----

bool within_texture_limits(const void* context, uint32_t w, uint32_t h, char (&why)[160]) {
    return within(*static_cast<const TextureLimits*>(context), w, h, why);
}

// ---- JPEG (libjpeg-turbo) ----

struct JpegError {
    jpeg_error_mgr mgr;
    std::jmp_buf jump;
    char* text;
};

[[noreturn]] void jpeg_on_error(j_common_ptr cinfo) {
    auto* e = reinterpret_cast<JpegError*>(cinfo->err);
    char message[JMSG_LENGTH_MAX];
    (*cinfo->err->format_message)(cinfo, message);
    std::snprintf(e->text, 160, "%.150s", message);
    std::longjmp(e->jump, 1);
}

// Warnings (level -1: e.g. the data ends early and libjpeg pads it) are counted, not printed; a
// decode with any is refused below. Trace messages (level >= 0) are ignored.
void jpeg_on_message(j_common_ptr cinfo, int level) {
    if (level < 0) ++cinfo->err->num_warnings;
}

// A progressive JPEG may hold any number of scans, each a pass over the whole image: a small file
// of thousands of scans takes minutes. More than this many is refused.
constexpr int kMaxJpegScans = 256;

struct Progress {
    jpeg_progress_mgr mgr;
    JpegError* error;
};

void jpeg_on_progress(j_common_ptr cinfo) {
    auto* d = reinterpret_cast<j_decompress_ptr>(cinfo);
    if (d->is_decompressor && d->input_scan_number > kMaxJpegScans) {
        std::snprintf(reinterpret_cast<Progress*>(cinfo->progress)->error->text, 160,
                      "more than %d progressive scans", kMaxJpegScans);
        std::longjmp(reinterpret_cast<Progress*>(cinfo->progress)->error->jump, 1);
    }
}

bool decode_jpeg(std::span<const uint8_t> bytes, const TextureLimits& limits, uint8_t*& pixels_out, uint32_t& w_out,
                 uint32_t& h_out, char (&error)[160]) {
    jpeg_decompress_struct cinfo;
    JpegError err;
    Progress progress;
    cinfo.err = jpeg_std_error(&err.mgr);
    err.mgr.error_exit = jpeg_on_error;
    err.mgr.emit_message = jpeg_on_message;
    err.text = error;
    progress.mgr.progress_monitor = jpeg_on_progress;
    progress.error = &err;
    uint8_t* volatile pixels = nullptr;
    uint8_t* volatile row = nullptr;
    if (setjmp(err.jump)) {
        delete[] pixels;
        delete[] row;
        jpeg_destroy_decompress(&cinfo);
        return false;
    }
    jpeg_create_decompress(&cinfo);
    cinfo.progress = &progress.mgr;
    cinfo.mem->max_memory_to_use = 256l << 20;
    jpeg_mem_src(&cinfo, bytes.data(), static_cast<unsigned long>(bytes.size()));
    jpeg_read_header(&cinfo, TRUE);
    char why[160];
    if (!within(limits, cinfo.image_width, cinfo.image_height, why)) {
        std::snprintf(error, sizeof error, "%s", why);
        std::longjmp(err.jump, 1);
    }
    if (cinfo.jpeg_color_space == JCS_CMYK || cinfo.jpeg_color_space == JCS_YCCK) {
        std::snprintf(error, sizeof error, "CMYK JPEG images are not supported");
        std::longjmp(err.jump, 1);
    }
    cinfo.out_color_space = JCS_RGB;
    jpeg_start_decompress(&cinfo);
    const uint32_t w = cinfo.output_width, h = cinfo.output_height;
    pixels = new uint8_t[4 * std::size_t(w) * h];
    row = new uint8_t[3 * std::size_t(w)];
    while (cinfo.output_scanline < h) {
        const uint32_t y = cinfo.output_scanline;
        JSAMPROW rows[1] = {row};
        if (jpeg_read_scanlines(&cinfo, rows, 1) != 1) {
            std::snprintf(error, sizeof error, "the file ends early (truncated)");
            std::longjmp(err.jump, 1);
        }
        uint8_t* out = pixels + 4 * std::size_t(w) * y;
        for (uint32_t x = 0; x < w; ++x) {
            out[4 * x] = row[3 * x];
            out[4 * x + 1] = row[3 * x + 1];
            out[4 * x + 2] = row[3 * x + 2];
            out[4 * x + 3] = 255;
        }
    }
    // libjpeg pads a truncated file with an EOI and only warns: count that as truncation.
    if (cinfo.err->num_warnings > 0) {
        std::snprintf(error, sizeof error, "the file is truncated or corrupt (%ld decoder warnings)", cinfo.err->num_warnings);
        std::longjmp(err.jump, 1);
    }
    jpeg_finish_decompress(&cinfo);
    jpeg_destroy_decompress(&cinfo);
    delete[] row;
    pixels_out = pixels;
    w_out = w;
    h_out = h;
    return true;
}

}  // namespace

TextureCodec texture_codec(std::span<const uint8_t> bytes) {
    static constexpr uint8_t kPng[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    if (bytes.size() >= 8 && std::memcmp(bytes.data(), kPng, 8) == 0) return TextureCodec::Png;
    if (bytes.size() >= 3 && bytes[0] == 0xff && bytes[1] == 0xd8 && bytes[2] == 0xff) return TextureCodec::Jpeg;
    return TextureCodec::Unknown;
}

RgbaImage decode_texture(std::span<const uint8_t> bytes, const std::string& name, const TextureLimits& limits) {
    const TextureCodec codec = texture_codec(bytes);
    if (codec == TextureCodec::Unknown) throw ImageReadError(name + ": neither a PNG nor a JPEG image");
    uint8_t* pixels = nullptr;
    uint32_t w = 0, h = 0;
    char error[160] = "unspecified error";
    std::unique_ptr<uint8_t[]> owned;
    if (codec == TextureCodec::Png) {
        PngPixels png;
        if (!decode_png(bytes, false, within_texture_limits, &limits, png, error))
            throw ImageReadError(name + ": not a readable PNG: " + error);
        owned = std::move(png.data);
        pixels = owned.get();
        w = png.width;
        h = png.height;
    } else {
        if (!decode_jpeg(bytes, limits, pixels, w, h, error)) throw ImageReadError(name + ": not a readable JPEG: " + error);
        owned.reset(pixels);
    }
    RgbaImage out;
    out.width = w;
    out.height = h;
    out.pixels.assign(pixels, pixels + 4 * std::size_t(w) * h);
    return out;
}

}  // namespace lambert
