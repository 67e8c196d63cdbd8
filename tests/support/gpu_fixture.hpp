// GpuTest: a fixture for tests that render on the Vulkan device (lavapipe in CI) with the Khronos
// validation layer (plus synchronization validation) on. Any validation message during a test
// fails it.
#pragma once

#include <memory>
#include <optional>

#include <gtest/gtest.h>

#include "image/image.hpp"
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

    static vk::Context& context() { return *ctx_; }

private:
    static std::unique_ptr<vk::Context> ctx_;
    uint32_t messages_at_start_ = 0;
};

}  // namespace lambert::test
