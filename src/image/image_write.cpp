#include "image/image_write.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>

#include <unistd.h>

#include "image/exr_io.hpp"
#include "image/png_encode.hpp"
#include "image/png_io.hpp"
#include "io/standard_output.hpp"

namespace lambert {

uint16_t to_unorm16(float v) {
    if (!(v > 0.0f)) return 0;
    if (v >= 1.0f) return 65535;
    return static_cast<uint16_t>(std::lround(double(v) * 65535.0));
}

namespace {

// Straight alpha from the premultiplied 8-bit values the target stores.
uint8_t unpremultiply8(uint8_t c, uint8_t a) {
    if (a == 0) return 0;
    if (a == 255) return c;
    return static_cast<uint8_t>(std::min(255u, (unsigned(c) * 255u + a / 2u) / a));
}

PngRows rgba8_rows(const ImageView8& img) {
    PngRows rows;
    rows.width = img.width;
    rows.height = img.height;
    rows.bit_depth = 8;
    rows.channels = 4;
    rows.row = [img](uint32_t y, uint8_t* dst) {
        const uint8_t* src = img.data + y * img.row_pitch;
        for (uint32_t x = 0; x < img.width; ++x, src += 4, dst += 4) {
            const uint8_t a = src[3];
            for (int c = 0; c < 3; ++c) dst[c] = unpremultiply8(src[c], a);
            dst[3] = a;
        }
    };
    return rows;
}

PngRows rgba16_rows(const ImageViewF& img, bool alpha) {
    PngRows rows;
    rows.width = img.width;
    rows.height = img.height;
    rows.bit_depth = 16;
    rows.channels = alpha ? 4 : 3;
    rows.row = [img, alpha](uint32_t y, uint8_t* dst) {
        const float* src = img.data + y * img.row_pitch;
        for (uint32_t x = 0; x < img.width; ++x, src += 4) {
            const float a = src[3];
            for (int c = 0; c < (alpha ? 4 : 3); ++c) {
                float v = src[c];
                if (alpha && c < 3) v = a > 0.0f ? v / a : 0.0f;
                const uint16_t q = to_unorm16(v);
                *dst++ = uint8_t(q >> 8);  // PNG stores 16-bit samples big-endian
                *dst++ = uint8_t(q & 0xff);
            }
        }
    };
    return rows;
}

// The encoder of `spec`, writing to a stream.
Encoder encoder_for(const FramePixels& pixels, const OutputSpec& spec, const std::function<bool()>& cancel) {
    switch (spec.format) {
        case ImageFormat::png8:
            if (!pixels.rgba8.data) throw std::logic_error("write_image: an 8-bit PNG needs the 8-bit pixels");
            if (!spec.alpha)
                return [&](std::FILE* f) { return png_outcome([&] { return encode_png(f, pixels.rgba8, cancel); }); };
            return [&](std::FILE* f) {
                return png_outcome([&] { return encode_png_rows(f, rgba8_rows(pixels.rgba8), cancel); });
            };
        case ImageFormat::png16:
            if (!pixels.rgbaf.data) throw std::logic_error("write_image: a 16-bit PNG needs the float pixels");
            return [&](std::FILE* f) {
                return png_outcome([&] { return encode_png_rows(f, rgba16_rows(pixels.rgbaf, spec.alpha), cancel); });
            };
        case ImageFormat::exr_half:
        case ImageFormat::exr_float:
            break;
    }
    return [&](std::FILE* f) -> std::string {
        std::optional<std::vector<char>> bytes;
        try {
            bytes = encode_exr(pixels, spec, cancel);
        } catch (const std::runtime_error& e) {
            return e.what();
        }
        if (!bytes) return kEncodeCancelled;
        errno = 0;
        if (std::fwrite(bytes->data(), 1, bytes->size(), f) != bytes->size())
            return errno != 0 ? std::strerror(errno) : "write failed";
        return {};
    };
}

struct FileCloser {
    void operator()(std::FILE* f) const { std::fclose(f); }
};

void write_stdout(const Encoder& encoder) {
    std::unique_ptr<std::FILE, FileCloser> f(::fdopen(::dup(image_output_fd()), "wb"));
    if (!f) throw ImageFileError(std::string("cannot write to standard output: ") + std::strerror(errno));
    std::string error = encoder(f.get());
    if (error.empty() && std::fflush(f.get()) != 0) error = std::strerror(errno);
    if (std::fclose(f.release()) != 0 && error.empty()) error = std::strerror(errno);
    if (error == kEncodeCancelled) throw WriteCancelled("writing to standard output was cancelled; the stream is truncated");
    if (!error.empty()) throw ImageFileError("cannot write to standard output: " + error);
}

}  // namespace

std::vector<uint8_t> encode_image(const FramePixels& pixels, const OutputSpec& spec) {
    char* buf = nullptr;
    std::size_t size = 0;
    std::FILE* f = ::open_memstream(&buf, &size);
    if (!f) throw ImageFileError(std::string("cannot encode the image in memory: ") + std::strerror(errno));
    std::string error;
    try {
        error = encoder_for(pixels, spec, {})(f);
    } catch (...) {
        std::fclose(f);
        std::free(buf);
        throw;
    }
    if (std::fclose(f) != 0 && error.empty()) error = std::strerror(errno);
    std::vector<uint8_t> bytes(reinterpret_cast<uint8_t*>(buf), reinterpret_cast<uint8_t*>(buf) + size);
    std::free(buf);
    if (!error.empty()) throw ImageFileError("cannot encode the image in memory: " + error);
    return bytes;
}

void write_image(const std::filesystem::path& path, const FramePixels& pixels, const OutputSpec& spec,
                 const std::function<bool()>& cancel) {
    if (pixels.width() == 0 || pixels.height() == 0)
        throw ImageFileError(path.string() + ": cannot write an empty image");
    if (spec.format == ImageFormat::png8 && !spec.alpha && path != "-") {
        write_png(path, pixels.rgba8, cancel);  // lambert's original path, unchanged
        return;
    }
    const Encoder encoder = encoder_for(pixels, spec, cancel);
    if (path == "-") {
        write_stdout(encoder);
        return;
    }
    write_encoded(path, encoder, cancel);
}

}  // namespace lambert
