// The texture filters of `lambert bench accuracy` on the GPU against the textured floor's
// footprint reference, where the two must agree: head on at one texel per pixel, with pixel and
// texel edges lined up, every filter reads exactly the texel that covers the pixel (level 0 at
// the pixel's centre), and the reference is the average over that texel. ±1 LSB on every pixel.
// This guards the reference (its sRGB decode, its integral, its lighting) and the bench's
// filter-to-sampler mapping against the renderer; on a CPU device, whose anisotropic filter
// fails here, it records that it still does.
#include <cstdio>
#include <string>

#include "bench/accuracy_compare.hpp"
#include "bench/accuracy_configs.hpp"
#include "bench/accuracy_reference.hpp"
#include "bench/accuracy_scenes.hpp"
#include "support/gpu_fixture.hpp"

namespace lambert::bench {
namespace {

using test::GpuTest;
using TextureFilters = GpuTest;

TEST_F(TextureFilters, HeadOnAtOneTexelPerPixelEveryFilterMatchesTheFootprintReference) {
    const Extent size{64, 64};
    const BenchScene scene = textured_floor("head-on", 0.0, 30.0, 1.0, size.height);
    const ReferenceImage reference = make_reference(scene, size);
    const bool cpu = context().properties().deviceType == VK_PHYSICAL_DEVICE_TYPE_CPU;
    for (const Config& c : filter_grid(context().sampler_anisotropy())) {
        SCOPED_TRACE(c.id());
        const RgbaImage img = render(textured_scene(scene, c.filter), size, c.variant);
        const PixelErrors e = compare(reference, img.view());
        std::printf("[texture filters] head on, %s: interior max %d, mean %.3f\n", c.id().c_str(), e.interior_max,
                    e.interior_mean);
        EXPECT_EQ(e.interior_pixels, size.width * size.height);
        const bool anisotropic = c.filter == Filter::Aniso2 || c.filter == Filter::Aniso16;
        if (anisotropic && cpu) {
            // lavapipe (Mesa 22.3) offers samplerAnisotropy, but its anisotropic filter is wrong
            // even here, where the footprint is one texel and every filter must return it
            // (measured: max 59, mean 20 LSB off): the reason lambert leaves it off on CPU
            // devices (render/gpu_textures.cpp). When this fails, the driver has been fixed:
            // measure again with `bench accuracy` and revisit that choice.
            EXPECT_GT(e.interior_max, 1) << "the CPU device's anisotropic filter now reads the texel";
        } else {
            EXPECT_LE(e.interior_max, 1);
        }
    }
}

}  // namespace
}  // namespace lambert::bench
