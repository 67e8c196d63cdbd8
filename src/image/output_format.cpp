#include "image/output_format.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>

namespace lambert {

namespace {

std::string lower(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return s;
}

}  // namespace

std::string describe(const OutputSpec& spec) {
    std::string s;
    switch (spec.format) {
        case ImageFormat::png8: s = "PNG 8-bit"; break;
        case ImageFormat::png16: s = "PNG 16-bit"; break;
        case ImageFormat::exr_half: s = "OpenEXR half"; break;
        case ImageFormat::exr_float: s = "OpenEXR float"; break;
    }
    s += spec.alpha ? " RGBA" : " RGB";
    if (spec.depth) s += " + Z";
    if (spec.srgb) s += ", sRGB-encoded";
    if (spec.normals) s += " + N.XYZ";
    return s;
}

OutputSpec output_spec_for(const std::string& name, const std::string& format, unsigned bit_depth, bool alpha,
                           bool depth, bool normals) {
    std::string kind = lower(format);
    if (!kind.empty() && kind != "png" && kind != "exr")
        throw OutputFormatError("--format: '" + format + "' is not png or exr");
    if (name != "-") {
        const std::string ext = lower(std::filesystem::path(name).extension().string());
        std::string by_name;
        if (ext == ".png") by_name = "png";
        else if (ext == ".exr") by_name = "exr";
        else if (ext.empty())
            by_name = kind.empty() ? "png" : kind;  // /dev/stdout, a FIFO, "out": PNG unless --format says
        else
            throw OutputFormatError("-o '" + name + "': '" + ext + "' is not an image format lambert writes (.png, .exr)");
        if (!kind.empty() && kind != by_name)
            throw OutputFormatError("--format " + kind + " disagrees with -o '" + name + "' (a ." + by_name + " name)");
        kind = by_name;
    } else if (kind.empty()) {
        kind = "png";
    }
    OutputSpec spec;
    spec.alpha = alpha;
    spec.depth = depth;
    spec.normals = normals;
    if (kind == "png") {
        if (bit_depth != 0 && bit_depth != 8 && bit_depth != 16)
            throw OutputFormatError("--bit-depth " + std::to_string(bit_depth) + ": PNG files are 8 or 16 bits per channel");
        if (depth) throw OutputFormatError("--depth-channel needs an OpenEXR output (.exr): PNG has no depth channel");
        if (normals)
            throw OutputFormatError("--normal-channels needs an OpenEXR output (.exr): PNG has no normal channels");
        spec.format = bit_depth == 16 ? ImageFormat::png16 : ImageFormat::png8;
    } else {
        if (bit_depth != 0 && bit_depth != 16 && bit_depth != 32)
            throw OutputFormatError("--bit-depth " + std::to_string(bit_depth) +
                                    ": OpenEXR channels are 16 (half) or 32 (float) bits");
        spec.format = bit_depth == 32 ? ImageFormat::exr_float : ImageFormat::exr_half;
    }
    return spec;
}

}  // namespace lambert
