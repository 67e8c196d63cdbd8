#include "image/exr_check.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace lambert {
namespace {

// A little-endian reader over the file that refuses to run past its end.
class Cursor {
public:
    explicit Cursor(std::span<const uint8_t> bytes) : bytes_(bytes) {}
    std::size_t pos() const { return pos_; }
    std::size_t left() const { return bytes_.size() - pos_; }
    void seek(uint64_t at) {
        if (at > bytes_.size()) throw std::runtime_error("an offset points past the end of the file");
        pos_ = std::size_t(at);
    }
    uint8_t peek() const {
        need(1);
        return bytes_[pos_];
    }
    uint32_t u32() {
        need(4);
        const uint8_t* p = bytes_.data() + pos_;
        pos_ += 4;
        return uint32_t(p[0]) | uint32_t(p[1]) << 8 | uint32_t(p[2]) << 16 | uint32_t(p[3]) << 24;
    }
    int32_t i32() { return static_cast<int32_t>(u32()); }
    uint64_t u64() {
        const uint64_t lo = u32();
        return lo | uint64_t(u32()) << 32;
    }
    std::string cstring(const char* what) {
        const std::size_t start = pos_;
        while (pos_ < bytes_.size() && bytes_[pos_] != 0) ++pos_;
        if (pos_ >= bytes_.size()) throw std::runtime_error(std::string("the file ends inside ") + what);
        if (pos_ - start > 255) throw std::runtime_error(std::string(what) + " is over 255 bytes");
        return std::string(reinterpret_cast<const char*>(bytes_.data()) + start, pos_++ - start);
    }
    void skip(std::size_t n) {
        need(n);
        pos_ += n;
    }
    std::span<const uint8_t> take(std::size_t n) {
        need(n);
        pos_ += n;
        return bytes_.subspan(pos_ - n, n);
    }

private:
    void need(std::size_t n) const {
        if (n > left()) throw std::runtime_error("the file ends early");
    }
    std::span<const uint8_t> bytes_;
    std::size_t pos_ = 0;
};

// Bytes per pixel over the channels of a chlist: name\0, int32 pixel type (0 uint, 1 half,
// 2 float), uint8 pLinear, three reserved bytes, int32 x and y sampling; an empty name ends it,
// and must be the attribute's last byte (the library parses the list and ignores the size).
uint32_t channel_bytes(std::span<const uint8_t> list) {
    Cursor c(list);
    uint32_t bytes = 0;
    for (int n = 0; c.peek() != 0; ++n) {
        if (n == 64) throw std::runtime_error("more than 64 channels");
        const std::string name = c.cstring("a channel name");
        const uint32_t type = c.u32();
        c.skip(4);  // pLinear, reserved
        const uint32_t xs = c.u32(), ys = c.u32();
        if (type > 2) throw std::runtime_error("channel '" + name + "' has an unknown pixel type");
        if (xs != 1 || ys != 1) throw std::runtime_error("channel '" + name + "' is subsampled");
        bytes += type == 1 ? 2 : 4;
    }
    if (bytes == 0) throw std::runtime_error("the image has no channels");
    if (c.left() != 1) throw std::runtime_error("the channel list does not end where its attribute does");
    return bytes;
}

// The library reads a value of a type it knows by parsing it, not by the attribute's size, and
// reads on from where its parse stopped: a size that disagrees with the value would make it read
// a different file from the one checked here. So known fixed-size types must have their size,
// and the variable ones that allocate what they state are checked or refused.
void check_value(const std::string& name, const std::string& type, std::span<const uint8_t> value) {
    static const std::pair<const char*, std::size_t> kFixed[] = {
        {"box2i", 16},   {"box2f", 16},  {"compression", 1}, {"lineOrder", 1},      {"float", 4},  {"double", 8},
        {"int", 4},      {"v2i", 8},     {"v2f", 8},         {"v2d", 16},           {"v3i", 12},   {"v3f", 12},
        {"v3d", 24},     {"m33f", 36},   {"m33d", 72},       {"m44f", 64},          {"m44d", 128}, {"rational", 8},
        {"keycode", 28}, {"timecode", 8}, {"envmap", 1},     {"deepImageState", 1}, {"tiledesc", 9},
        {"chromaticities", 32}};
    for (const auto& [fixed, size] : kFixed)
        if (type == fixed && value.size() != size)
            throw std::runtime_error("attribute '" + name + "' of type " + type + " has " + std::to_string(value.size()) +
                                     " bytes, not " + std::to_string(size));
    if (type == "preview") {  // width, height, then width * height RGBA bytes
        Cursor c(value);
        const uint64_t w = c.u32(), h = c.u32();
        if (w * h * 4 != c.left()) throw std::runtime_error("attribute '" + name + "': a preview of the wrong size");
    } else if (type == "stringvector") {  // int32 length + bytes, to the end
        Cursor c(value);
        while (c.left() > 0) {
            const int32_t n = c.i32();
            if (n < 0) throw std::runtime_error("attribute '" + name + "': a negative string length");
            c.skip(std::size_t(n));
        }
    } else if (type == "floatvector") {
        if (value.size() % 4 != 0) throw std::runtime_error("attribute '" + name + "': not a whole number of floats");
    } else if (type == "idmanifest" || type == "bytes") {
        throw std::runtime_error("attribute '" + name + "' of type " + type + " is not read by lambert");
    }
}

// Scan lines per chunk of each compression (OpenEXR's numbering, 0 none to 9 DWAB).
int lines_per_block(uint8_t compression) {
    static constexpr int kLines[10] = {1, 1, 1, 16, 32, 16, 32, 32, 32, 256};
    if (compression > 9) throw std::runtime_error("unknown compression " + std::to_string(compression));
    return kLines[compression];
}

}  // namespace

void check_exr_file(std::span<const uint8_t> bytes, uint64_t max_pixels) {
    Cursor c(bytes);
    if (c.u32() != 20000630u) throw std::runtime_error("not an OpenEXR file");
    const uint32_t version = c.u32();
    if ((version & 0xff) != 2) throw std::runtime_error("OpenEXR version " + std::to_string(version & 0xff) + " is not 2");
    if ((version & 0x200) != 0) throw std::runtime_error("a tiled image: lambert compares scan-line images");
    if ((version & 0x800) != 0) throw std::runtime_error("deep data, not an image lambert compares");
    if ((version & 0x1000) != 0) throw std::runtime_error("a multi-part file: lambert compares single-part images");

    // The attributes the format requires of every header, with their types.
    static const std::pair<const char*, const char*> kRequired[] = {
        {"channels", "chlist"},        {"compression", "compression"}, {"dataWindow", "box2i"},
        {"displayWindow", "box2i"},    {"lineOrder", "lineOrder"},     {"pixelAspectRatio", "float"},
        {"screenWindowCenter", "v2f"}, {"screenWindowWidth", "float"}};
    std::vector<std::string> seen;
    uint32_t pixel_bytes = 0;
    uint8_t compression = 0;
    int32_t x0 = 0, y0 = 0, x1 = -1, y1 = -1;
    while (c.peek() != 0) {
        const std::string name = c.cstring("an attribute name");
        const std::string type = c.cstring("an attribute type");
        const int32_t size = c.i32();
        if (size < 0 || std::size_t(size) > c.left())
            throw std::runtime_error("attribute '" + name + "' claims " + std::to_string(size) + " bytes; the file has " +
                                     std::to_string(c.left()) + " after it");
        const std::span<const uint8_t> data = c.take(std::size_t(size));
        Cursor value(data);
        check_value(name, type, data);
        for (const auto& [required, required_type] : kRequired)
            if (name == required && type != required_type)
                throw std::runtime_error("attribute '" + name + "' is of type '" + type + "', not " + required_type);
        if (name == "channels") pixel_bytes = channel_bytes(data);
        if (name == "compression") compression = value.peek();
        if (name == "dataWindow") {
            x0 = value.i32();
            y0 = value.i32();
            x1 = value.i32();
            y1 = value.i32();
        }
        seen.push_back(name);
    }
    c.skip(1);  // the empty name that ends the header
    for (const auto& required : kRequired)
        if (std::find(seen.begin(), seen.end(), required.first) == seen.end())
            throw std::runtime_error(std::string("the header lacks the required attribute '") + required.first + "'");
    const int64_t w = int64_t(x1) - x0 + 1, h = int64_t(y1) - y0 + 1;
    if (w <= 0 || h <= 0 || uint64_t(w) * uint64_t(h) > max_pixels)
        throw std::runtime_error("data window " + std::to_string(w) + "x" + std::to_string(h) +
                                 " is empty or larger than the limit of " + std::to_string(max_pixels) + " pixels");

    const int lines = lines_per_block(compression);
    const uint64_t chunks = (uint64_t(h) + uint64_t(lines) - 1) / uint64_t(lines);
    std::vector<uint64_t> offsets(chunks);
    for (uint64_t& o : offsets) o = c.u64();
    for (uint64_t i = 0; i < chunks; ++i) {
        c.seek(offsets[i]);
        const int64_t y = c.i32();
        const uint64_t size = c.u32();
        const int64_t first = int64_t(y0) + int64_t(i) * lines;
        const uint64_t block_lines = uint64_t(std::min<int64_t>(lines, int64_t(y1) - first + 1));
        if (y != first) throw std::runtime_error("chunk " + std::to_string(i) + " is not at its scan line");
        if (size > uint64_t(w) * block_lines * pixel_bytes || size > c.left())
            throw std::runtime_error("chunk " + std::to_string(i) + " claims " + std::to_string(size) +
                                     " bytes, more than its lines hold or the file has");
    }
}

}  // namespace lambert
