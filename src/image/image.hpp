// RGBA images: 8-bit (what a UNORM8 target stores and an 8-bit PNG holds) and 32-bit float
// (linear, unclamped values of a float target, e.g. for OpenEXR), each an owning buffer and a
// non-owning view with an explicit row pitch.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace lambert {

struct ImageView8 {
    const uint8_t* data = nullptr;  // RGBA, row y starts at data + y * row_pitch
    uint32_t width = 0;
    uint32_t height = 0;
    std::size_t row_pitch = 0;  // bytes, >= 4 * width

    const uint8_t* pixel(uint32_t x, uint32_t y) const { return data + y * row_pitch + 4 * std::size_t(x); }
};

struct RgbaImage {
    uint32_t width = 0;
    uint32_t height = 0;
    std::vector<uint8_t> pixels;  // tightly packed RGBA

    static RgbaImage copy_of(const ImageView8& v);
    ImageView8 view() const { return {pixels.data(), width, height, 4 * std::size_t(width)}; }
    const uint8_t* pixel(uint32_t x, uint32_t y) const { return pixels.data() + 4 * (std::size_t(y) * width + x); }
};

// Linear float RGBA: the values the shaders wrote (no clamp to [0, 1], no quantization), alpha
// 1 where a surface covers the pixel, the clear alpha elsewhere, the covered share with MSAA.
struct ImageViewF {
    const float* data = nullptr;  // RGBA, row y starts at data + y * row_pitch
    uint32_t width = 0;
    uint32_t height = 0;
    std::size_t row_pitch = 0;  // floats (not bytes), >= 4 * width

    const float* pixel(uint32_t x, uint32_t y) const { return data + y * row_pitch + 4 * std::size_t(x); }
};

struct RgbaImageF {
    uint32_t width = 0;
    uint32_t height = 0;
    std::vector<float> pixels;  // tightly packed RGBA

    static RgbaImageF copy_of(const ImageViewF& v);
    ImageViewF view() const { return {pixels.data(), width, height, 4 * std::size_t(width)}; }
    const float* pixel(uint32_t x, uint32_t y) const { return pixels.data() + 4 * (std::size_t(y) * width + x); }
};

}  // namespace lambert
