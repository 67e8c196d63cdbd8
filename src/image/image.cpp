#include "image/image.hpp"

#include <cstring>

namespace lambert {

RgbaImageF RgbaImageF::copy_of(const ImageViewF& v) {
    RgbaImageF img;
    img.width = v.width;
    img.height = v.height;
    img.pixels.resize(4 * std::size_t(v.width) * v.height);
    for (uint32_t y = 0; y < v.height; ++y)
        std::memcpy(img.pixels.data() + 4 * std::size_t(y) * v.width, v.data + y * v.row_pitch,
                    4 * std::size_t(v.width) * sizeof(float));
    return img;
}

}  // namespace lambert
