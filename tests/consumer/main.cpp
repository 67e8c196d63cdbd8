// A program outside lambert's tree, built against the installed package: renders the default
// scene at 64x36 (lavapipe where there is no GPU) and checks that it drew something: at least a
// tenth of its pixels differ from the "clear" scene, which is the same background with nothing
// drawn. Then a three-frame turntable must come in order. Exit 0 when all holds, 1 otherwise.
#include <cstdio>
#include <cstring>
#include <string>

#include <lambert/lambert.hpp>

int main() {
    try {
        lambert::Headless gpu;
        gpu.load_scene("clear", 64, 36);
        const lambert::Image background = gpu.render();
        gpu.load_scene("default", 64, 36);
        const lambert::Image image = gpu.render();

        std::size_t drawn = 0;
        for (uint32_t y = 0; y < image.height; ++y)
            for (uint32_t x = 0; x < image.width; ++x)
                drawn += std::memcmp(image.pixel(x, y), background.pixel(x, y), 4) != 0 ? 1 : 0;
        uint32_t frames = 0;  // how many came, in order
        gpu.render_turntable(3, 90.0, [&](uint32_t k, const lambert::Image& f) {
            if (k == frames && f.width == 64 && f.height == 36) ++frames;
        });

        const std::size_t pixels = std::size_t(image.width) * image.height;
        std::printf("consumer: lambert %s on %s: %zu of %zu pixels drawn, %u turntable frames\n",
                    lambert::version().c_str(), gpu.device_name().c_str(), drawn, pixels, frames);
        if (lambert::version() != PACKAGE_VERSION) {
            std::fprintf(stderr, "consumer: lambert::version() is %s, the package says %s\n",
                         lambert::version().c_str(), PACKAGE_VERSION);
            return 1;
        }
        return drawn * 10 >= pixels && frames == 3 ? 0 : 1;
    } catch (const lambert::Error& e) {
        std::fprintf(stderr, "consumer: lambert error (kind %d): %s\n", static_cast<int>(e.kind()), e.what());
        return 1;
    }
}
