#include "image/png_io.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include <png.h>
#include <unistd.h>

#include "image/png_encode.hpp"
#include "io/atomic_file.hpp"

namespace lambert {

RgbaImage RgbaImage::copy_of(const ImageView8& v) {
    RgbaImage img;
    img.width = v.width;
    img.height = v.height;
    img.pixels.resize(4 * std::size_t(v.width) * v.height);
    for (uint32_t y = 0; y < v.height; ++y)
        std::memcpy(img.pixels.data() + 4 * std::size_t(y) * v.width, v.data + y * v.row_pitch, 4 * std::size_t(v.width));
    return img;
}

namespace {

struct FileCloser {
    void operator()(std::FILE* f) const { std::fclose(f); }
};
using File = std::unique_ptr<std::FILE, FileCloser>;

}  // namespace

void write_encoded(const std::filesystem::path& path, const Encoder& encoder, const std::function<bool()>& cancel) {
    try {
        AtomicFile out(path);  // removed on every way out of this function unless committed
        std::FILE* raw = ::fdopen(::dup(out.fd()), "wb");
        if (!raw) throw ImageFileError("cannot write " + path.string() + ": " + std::strerror(errno));
        File f(raw);
        std::string error = encoder(f.get());
        if (error.empty() && std::fflush(f.get()) != 0) error = std::strerror(errno);
        if (std::fclose(f.release()) != 0 && error.empty()) error = std::strerror(errno);
        if (error.empty() && cancel && cancel()) error = kEncodeCancelled;
        if (error == kEncodeCancelled) throw WriteCancelled("writing " + path.string() + " was cancelled; nothing was written");
        if (!error.empty()) throw ImageFileError("cannot write " + path.string() + ": " + error);
        out.commit();
    } catch (const OutputFileError& e) {
        throw ImageFileError(e.what());
    }
}

std::string png_outcome(const std::function<EncodeOutcome()>& encode) {
    try {
        return encode() == EncodeOutcome::cancelled ? kEncodeCancelled : std::string();
    } catch (const PngEncodeError& e) {
        return e.what();
    }
}

void write_png(const std::filesystem::path& path, const ImageView8& image, const std::function<bool()>& cancel) {
    if (image.width == 0 || image.height == 0) throw ImageFileError(path.string() + ": cannot write an empty image");
    write_encoded(path, [&](std::FILE* f) { return png_outcome([&] { return encode_png(f, image, cancel); }); }, cancel);
}

RgbaImage read_png(const std::filesystem::path& path) {
    png_image image{};
    image.version = PNG_IMAGE_VERSION;
    if (!png_image_begin_read_from_file(&image, path.c_str()))
        throw ImageFileError("cannot read " + path.string() + ": " + image.message);
    image.format = PNG_FORMAT_RGBA;
    RgbaImage out;
    out.width = image.width;
    out.height = image.height;
    out.pixels.resize(PNG_IMAGE_SIZE(image));
    if (!png_image_finish_read(&image, nullptr, out.pixels.data(), 0, nullptr)) {
        const std::string message = image.message;
        png_image_free(&image);
        throw ImageFileError(path.string() + ": not a readable PNG: " + message);
    }
    return out;
}

}  // namespace lambert
