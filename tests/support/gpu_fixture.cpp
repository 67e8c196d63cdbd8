#include "support/gpu_fixture.hpp"

#include <cstdio>

#include "render/offscreen_target.hpp"
#include "render/renderer.hpp"

namespace lambert::test {

std::unique_ptr<vk::Context> GpuTest::ctx_;

void GpuTest::SetUpTestSuite() {
    if (ctx_) return;
    vk::ContextOptions options;
    options.validation = true;
    ctx_ = std::make_unique<vk::Context>(options);
    std::printf("[gpu] device: %s, validation layer %s\n", ctx_->properties().deviceName,
                ctx_->validation_layer_version().c_str());
}

void GpuTest::TearDownTestSuite() {
    if (!ctx_) return;
    const auto counter = ctx_->message_counter();
    const uint32_t before = counter->total();
    ctx_.reset();  // the layer reports leaked objects at vkDestroyDevice: count those too
    if (counter->total() != before)
        ADD_FAILURE() << counter->total() - before << " validation message(s) while destroying the device";
}

void GpuTest::SetUp() {
    ASSERT_TRUE(ctx_ && ctx_->validation_enabled()) << "GPU tests need the validation layer";
    messages_at_start_ = ctx_->message_count();
}

void GpuTest::TearDown() {
    EXPECT_EQ(ctx_->message_count(), messages_at_start_) << "validation messages during this test (see stderr)";
}

RgbaImage GpuTest::render(const Scene& scene, Extent extent, std::optional<Variant> variant, Variant* chosen) {
    Renderer renderer(*ctx_, OffscreenTarget::kFormat);
    renderer.set_scene(scene, variant);
    if (chosen) *chosen = renderer.variant().variant;
    HeadlessFrames frames(*ctx_, extent);
    return RgbaImage::copy_of(frames.render(renderer, scene.camera));
}

RgbaImage GpuTest::render_with(const Scene& scene, Extent extent, const std::function<void(Renderer&)>& configure,
                               const std::function<void(const Renderer&)>& inspect) {
    Renderer renderer(*ctx_, OffscreenTarget::kFormat);
    renderer.set_scene(scene);
    if (configure) configure(renderer);
    HeadlessFrames frames(*ctx_, extent);
    RgbaImage image = RgbaImage::copy_of(frames.render(renderer, scene.camera));
    if (inspect) inspect(renderer);
    return image;
}

}  // namespace lambert::test
