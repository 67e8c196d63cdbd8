#include "image/exr_io.hpp"

#include "image/exr_check.hpp"

#include <algorithm>
#include <utility>
#include <cstring>
#include <limits>
#include <stdexcept>

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfIO.h>
#include <OpenEXR/ImfInputFile.h>
#include <OpenEXR/ImfOutputFile.h>
#include <OpenEXR/ImfVersion.h>
#include <Imath/half.h>

namespace lambert {
namespace {

constexpr int kLinesPerPoll = 64;  // a multiple of ZIP's 16-line blocks
constexpr int kMaxSide = 1 << 16;  // widest and tallest data window read
constexpr int kMaxTile = 1 << 10;  // tiled files: the largest tile (the library allocates a tile's buffer)
// zlib level 1 rather than the library's default 4: at 1080p ~20 % less CPU for a file 5-30 %
// larger (docs/performance.md#output-formats).
constexpr int kZipLevel = 1;

class MemoryOut final : public Imf::OStream {
public:
    MemoryOut() : Imf::OStream("(memory)") {}
    void write(const char c[], int n) override {
        if (pos_ + std::size_t(n) > data_.size()) data_.resize(pos_ + std::size_t(n));
        std::memcpy(data_.data() + pos_, c, std::size_t(n));
        pos_ += std::size_t(n);
    }
    uint64_t tellp() override { return pos_; }
    void seekp(uint64_t pos) override { pos_ = std::size_t(pos); }
    std::vector<char>& data() { return data_; }

private:
    std::vector<char> data_;
    std::size_t pos_ = 0;
};

class MemoryIn final : public Imf::IStream {
public:
    explicit MemoryIn(std::span<const uint8_t> bytes) : Imf::IStream("(memory)"), bytes_(bytes) {}
    bool read(char c[], int n) override {
        if (n < 0 || pos_ > bytes_.size() || std::size_t(n) > bytes_.size() - pos_)
            throw std::runtime_error("the file ends early");
        std::memcpy(c, bytes_.data() + pos_, std::size_t(n));
        pos_ += std::size_t(n);
        return pos_ < bytes_.size();
    }
    uint64_t tellg() override { return pos_; }
    void seekg(uint64_t pos) override { pos_ = std::size_t(std::min<uint64_t>(pos, bytes_.size() + 1)); }

private:
    std::span<const uint8_t> bytes_;
    std::size_t pos_ = 0;
};

// The header(s) walked before OpenEXR reads them. The library allocates what a header states
// before it checks it against the file: an attribute's stated size (an unknown type of 1.8 GB
// took 6 s and as many page faults in the fuzz build), and for a header without the attributes
// the format requires, defaults and tables that took 5 s more. So here every attribute's size
// must fit in the bytes after it, the attributes OpenEXR requires of every header must be there,
// and the data window must be within `max_pixels`. Layout: magic, version (4 + 4 bytes), then
// per header attributes of name\0 type\0 int32-size data, ended by an empty name; a multi-part
// file (version bit 12) has headers until an empty one.
}  // namespace

bool is_exr(std::span<const uint8_t> bytes) {
    return bytes.size() >= 4 && Imf::isImfMagic(reinterpret_cast<const char*>(bytes.data()));
}

std::optional<std::vector<char>> encode_exr(const FramePixels& pixels, const OutputSpec& spec,
                                            const std::function<bool()>& cancel) {
    const ImageViewF& img = pixels.rgbaf;
    if (!img.data) throw std::logic_error("encode_exr needs the float pixels of a frame");
    if (spec.depth && !pixels.depth) throw std::logic_error("encode_exr: a Z channel was asked for without depth");
    if (spec.normals && !pixels.normals) throw std::logic_error("encode_exr: normal channels were asked for without normals");
    const Imf::PixelType colour = spec.format == ImageFormat::exr_float ? Imf::FLOAT : Imf::HALF;
    Imf::Header header(int(img.width), int(img.height));
    header.compression() = Imf::ZIP_COMPRESSION;
    header.zipCompressionLevel() = kZipLevel;
    const char* names[4] = {"R", "G", "B", "A"};
    const int channels = spec.alpha ? 4 : 3;
    for (int c = 0; c < channels; ++c) header.channels().insert(names[c], Imf::Channel(colour));
    if (spec.depth) header.channels().insert("Z", Imf::Channel(Imf::FLOAT));
    // Layer "N" (the usual name of a normal pass), components X, Y, Z: OpenEXR's layer
    // convention, channel C of layer L is "L.C" (docs/cli.md#output-formats).
    const char* normal_names[3] = {"N.X", "N.Y", "N.Z"};
    if (spec.normals)
        for (const char* n : normal_names) header.channels().insert(n, Imf::Channel(Imf::FLOAT));

    // OpenEXR converts no pixel types on output: half channels are written from a half copy
    // of each block of lines, float channels straight from the frame.
    const bool half = colour == Imf::HALF;
    const std::size_t w = img.width;
    std::vector<Imath::half> block(half ? 4 * w * kLinesPerPoll : 0);
    MemoryOut out;
    try {
        Imf::OutputFile file(out, header, Imf::globalThreadCount());
        for (int y = 0; y < int(img.height); y += kLinesPerPoll) {
            if (cancel && cancel()) return std::nullopt;
            const int lines = std::min(kLinesPerPoll, int(img.height) - y);
            Imf::FrameBuffer fb;
            for (int c = 0; c < channels; ++c) {
                if (half) {
                    for (int row = 0; row < lines; ++row) {
                        const float* src = img.data + std::size_t(y + row) * img.row_pitch + c;
                        Imath::half* dst = block.data() + (std::size_t(c) * kLinesPerPoll + row) * w;
                        for (std::size_t x = 0; x < w; ++x) dst[x] = Imath::half(src[4 * x]);
                    }
                    fb.insert(names[c], Imf::Slice::Make(Imf::HALF, block.data() + std::size_t(c) * kLinesPerPoll * w,
                                                         Imath::V2i(0, y), int64_t(w), lines, sizeof(Imath::half),
                                                         w * sizeof(Imath::half)));
                } else {
                    fb.insert(names[c], Imf::Slice::Make(Imf::FLOAT, img.data + std::size_t(y) * img.row_pitch + c,
                                                         Imath::V2i(0, y), int64_t(w), lines, 4 * sizeof(float),
                                                         img.row_pitch * sizeof(float)));
                }
            }
            if (spec.depth)
                fb.insert("Z", Imf::Slice::Make(Imf::FLOAT, pixels.depth + std::size_t(y) * w, Imath::V2i(0, y),
                                                int64_t(w), lines, sizeof(float), w * sizeof(float)));
            if (spec.normals)
                for (int c = 0; c < 3; ++c)
                    fb.insert(normal_names[c], Imf::Slice::Make(Imf::FLOAT, pixels.normals + 4 * std::size_t(y) * w + c,
                                                                Imath::V2i(0, y), int64_t(w), lines, 4 * sizeof(float),
                                                                4 * w * sizeof(float)));
            file.setFrameBuffer(fb);
            file.writePixels(lines);
        }
    } catch (const std::exception& e) {
        throw std::runtime_error(std::string("OpenEXR: ") + e.what());
    }
    return std::move(out.data());
}

RgbaImageF decode_exr(std::span<const uint8_t> bytes, const std::string& name, uint64_t max_pixels) {
    try {
        // The library's own limit, checked while it reads the header (before it sizes its
        // offset tables); the pixel budget below is checked before lambert allocates.
        Imf::Header::setMaxImageSize(kMaxSide, kMaxSide);
        Imf::Header::setMaxTileSize(kMaxTile, kMaxTile);
        check_exr_file(bytes, max_pixels);  // before the library allocates anything the file states
        MemoryIn in(bytes);
        Imf::InputFile file(in, 1);
        const Imath::Box2i dw = file.header().dataWindow();
        const int64_t w = int64_t(dw.max.x) - dw.min.x + 1, h = int64_t(dw.max.y) - dw.min.y + 1;
        if (w <= 0 || h <= 0 || uint64_t(w) * uint64_t(h) > max_pixels || w > std::numeric_limits<int32_t>::max() ||
            h > std::numeric_limits<int32_t>::max())
            throw std::runtime_error("data window " + std::to_string(w) + "x" + std::to_string(h) +
                                     " is empty or larger than the limit of " + std::to_string(max_pixels) + " pixels");
        const Imf::ChannelList& ch = file.header().channels();
        const bool grey = !ch.findChannel("R") && !ch.findChannel("G") && !ch.findChannel("B") && ch.findChannel("Y");
        RgbaImageF img;
        img.width = uint32_t(w);
        img.height = uint32_t(h);
        img.pixels.assign(4 * std::size_t(w) * std::size_t(h), 0.0f);
        const std::size_t xs = 4 * sizeof(float), ys = std::size_t(w) * xs;
        float* first = img.pixels.data();
        const auto slice = [&](int c, double fill) {
            return Imf::Slice::Make(Imf::FLOAT, first + c, dw, xs, ys, 1, 1, fill);
        };
        Imf::FrameBuffer fb;
        if (grey) {
            fb.insert("Y", slice(0, 0.0));  // copied to G and B below
        } else {
            fb.insert("R", slice(0, 0.0));
            fb.insert("G", slice(1, 0.0));
            fb.insert("B", slice(2, 0.0));
        }
        fb.insert("A", slice(3, 1.0));
        file.setFrameBuffer(fb);
        file.readPixels(dw.min.y, dw.max.y);
        if (grey)
            for (std::size_t i = 0; i < img.pixels.size(); i += 4) img.pixels[i + 1] = img.pixels[i + 2] = img.pixels[i];
        return img;
    } catch (const std::exception& e) {
        throw std::runtime_error(name + ": not a readable OpenEXR file: " + e.what());
    }
}

}  // namespace lambert
