// GpuTest: a fixture for tests that render on the Vulkan device (lavapipe in CI) with the Khronos
// validation layer (plus synchronization validation) on. Any validation message during a test
// fails it.
#pragma once

#include <functional>
#include <memory>
#include <optional>

#include <gtest/gtest.h>

#include "image/image.hpp"
#include "render/renderer.hpp"
#include "render/variant.hpp"
#include "scene/scene.hpp"
#include "vk/context.hpp"

namespace lambert::test {

class GpuTest : public ::testing::Test {
protected:
    static void SetUpTestSuite();
    static void TearDownTestSuite();
    void SetUp() override;
    void TearDown() override;

    // Renders `scene` at `extent` (forcing `variant` when given) and returns a copy of the pixels.
    RgbaImage render(const Scene& scene, Extent extent, std::optional<Variant> variant = std::nullopt,
                     Variant* chosen = nullptr);
    // The same with the renderer at hand: `configure` runs after set_scene (e.g. to switch a
    // culling mode), `inspect` after the frame (e.g. to read its culling counters).
    RgbaImage render_with(const Scene& scene, Extent extent, const std::function<void(Renderer&)>& configure,
                          const std::function<void(const Renderer&)>& inspect = {});

    static vk::Context& context() { return *ctx_; }

private:
    static std::unique_ptr<vk::Context> ctx_;
    uint32_t messages_at_start_ = 0;
};

}  // namespace lambert::test
