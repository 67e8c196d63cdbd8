#include "image/image_read.hpp"

#include <cstdio>
#include <cstring>
#include <fstream>
#include <vector>

#include "image/exr_io.hpp"
#include "image/png_decode.hpp"

namespace lambert {
namespace {

// The reference reader's budget on the IHDR's claim.
bool within_limits(const void* context, uint32_t w, uint32_t h, char (&why)[160]) {
    const auto& limits = *static_cast<const ImageReadLimits*>(context);
    if (w > limits.max_side || h > limits.max_side) {
        std::snprintf(why, sizeof why, "image %ux%u is wider or taller than the limit of %u pixels", w, h, limits.max_side);
        return false;
    }
    if (uint64_t(w) * h > limits.max_pixels) {
        std::snprintf(why, sizeof why, "image %ux%u is larger than the limit of %llu pixels", w, h,
                      static_cast<unsigned long long>(limits.max_pixels));
        return false;
    }
    return true;
}

}  // namespace

DecodedImage decode_image(std::span<const uint8_t> bytes, const std::string& name, const ImageReadLimits& limits) {
    static constexpr uint8_t kPng[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    DecodedImage d;
    if (bytes.size() >= 8 && std::memcmp(bytes.data(), kPng, 8) == 0) {
        PngPixels png;
        char error[160] = "unspecified error";
        if (!decode_png(bytes, true, within_limits, &limits, png, error))
            throw ImageReadError(name + ": not a readable PNG: " + error);
        d.kind = std::string("PNG ") + (png.file_depth == 16 ? "16" : "8") + "-bit " + (png.grey ? "grey" : "RGB") +
                 (png.alpha ? "A" : "");
        d.pixels.width = png.width;
        d.pixels.height = png.height;
        d.pixels.pixels.resize(4 * std::size_t(png.width) * png.height);
        const uint8_t* p = png.data.get();
        for (std::size_t i = 0; i < d.pixels.pixels.size(); ++i)
            d.pixels.pixels[i] = png.bytes_per_sample == 2 ? float((uint32_t(p[2 * i]) << 8 | p[2 * i + 1]) / 65535.0)
                                                           : float(p[i] / 255.0);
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
