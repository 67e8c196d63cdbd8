// Positive controls for the validation set-up that every GPU test relies on. Each case breaks a
// Vulkan rule on purpose, here and nowhere else, and asserts that lambert's messenger counted a
// message of the expected kind:
//   - core validation: a copy from an image whose layout was never transitioned;
//   - synchronization validation: two copies into one buffer with no barrier between them;
//   - object tracking at vkDestroyDevice: an event left alive, counted through
//     Context::message_counter() after the Context is gone (as the GPU fixture and the CLI do).
// A layer that is missing, silently disabled, or loaded without synchronization validation makes
// these fail, so "zero messages" in the other GPU tests cannot pass vacuously.
#include <algorithm>
#include <cstdio>
#include <cstddef>
#include <cstdlib>
#include <cstring>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "render/frame_images.hpp"
#include "vk/barrier.hpp"
#include "vk/check.hpp"
#include "vk/commands.hpp"
#include "vk/context.hpp"
#include "vk/memory.hpp"

namespace lambert {
namespace {

constexpr VkFormat kFormat = VK_FORMAT_R8G8B8A8_UNORM;
constexpr VkExtent2D kExtent{16, 16};

std::unique_ptr<vk::Context> make_context() {
    vk::ContextOptions options;
    options.validation = true;
    options.print_messages = false;  // the expected messages are printed below, labelled as such
    auto ctx = std::make_unique<vk::Context>(options);
    std::printf("[positive control] device: %s, validation layer %s\n", ctx->properties().deviceName,
                ctx->validation_layer_version().c_str());
    return ctx;
}

bool any_id(const vk::MessageCounter& counter, const std::string& prefix) {
    const std::vector<std::string> ids = counter.ids();
    return std::any_of(ids.begin(), ids.end(), [&](const std::string& id) { return id.rfind(prefix, 0) == 0; });
}

void print_ids(const char* what, const vk::MessageCounter& counter) {
    for (const std::string& id : counter.ids())
        std::printf("[positive control] %s: layer reported %s\n", what, id.c_str());
}

// One primary command buffer in its own pool, recording on construction; end() ends it.
class Recording {
public:
    explicit Recording(const vk::Context& ctx)
        : pool_(vk::create_command_pool(ctx)), cmd_(vk::allocate_command_buffer(ctx, pool_.get())) {
        VkCommandBufferBeginInfo bi{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
        bi.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
        VK_CHECK(vkBeginCommandBuffer(cmd_, &bi));
    }

    VkCommandBuffer cmd() const { return cmd_; }
    void end() { VK_CHECK(vkEndCommandBuffer(cmd_)); }

private:
    vk::UniqueCommandPool pool_;
    VkCommandBuffer cmd_ = VK_NULL_HANDLE;
};

void submit_and_wait(const vk::Context& ctx, VkCommandBuffer cmd) {
    VkSubmitInfo si{VK_STRUCTURE_TYPE_SUBMIT_INFO};
    si.commandBufferCount = 1;
    si.pCommandBuffers = &cmd;
    VK_CHECK(vkQueueSubmit(ctx.queue(), 1, &si, VK_NULL_HANDLE));
    VK_CHECK(vkQueueWaitIdle(ctx.queue()));
}

void copy_to_buffer(VkCommandBuffer cmd, const vk::Image& image, const vk::Buffer& buffer) {
    VkBufferImageCopy region{};
    region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    region.imageExtent = {kExtent.width, kExtent.height, 1};
    vkCmdCopyImageToBuffer(cmd, image.handle(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, buffer.handle(), 1, &region);
}

vk::Image colour_image(const vk::Context& ctx) {
    return vk::Image(ctx, {kFormat, kExtent, VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
                           VK_IMAGE_ASPECT_COLOR_BIT, VK_SAMPLE_COUNT_1_BIT});
}

vk::Buffer readback_buffer(const vk::Context& ctx) {
    return vk::Buffer(ctx, VkDeviceSize{4} * kExtent.width * kExtent.height, VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                      vk::HostAccess::Read);
}

TEST(ValidationControl, CoreValidationReportsAMissingLayoutTransition) {
    auto ctx = make_context();
    const auto counter = ctx->message_counter();
    {
        const vk::Image image = colour_image(*ctx);
        const vk::Buffer buffer = readback_buffer(*ctx);
        ASSERT_EQ(counter->total(), 0u) << "the set-up itself must be clean";
        Recording rec(*ctx);
        copy_to_buffer(rec.cmd(), image, buffer);  // the image is still UNDEFINED: no transition
        rec.end();
        submit_and_wait(*ctx, rec.cmd());  // core validation checks image layouts at submit
    }
    print_ids("missing layout transition", *counter);
    EXPECT_GT(ctx->message_count(), 0u) << "core validation did not report a copy from an UNDEFINED image";
    EXPECT_GT(counter->errors.load(), 0u);
    EXPECT_FALSE(any_id(*counter, "SYNC-")) << "this is a core rule, not a hazard";
    EXPECT_TRUE(any_id(*counter, "VUID-vkCmdCopyImageToBuffer-srcImageLayout") ||
                any_id(*counter, "UNASSIGNED-CoreValidation-DrawState-InvalidImageLayout"))
        << "expected the image-layout rule of vkCmdCopyImageToBuffer";
}

TEST(ValidationControl, SynchronizationValidationReportsAWriteAfterWriteHazard) {
    auto ctx = make_context();
    const auto counter = ctx->message_counter();
    {
        const vk::Image image = colour_image(*ctx);
        const vk::Buffer buffer = readback_buffer(*ctx);
        Recording rec(*ctx);
        // A correct transition first, so that core validation has nothing to say.
        vk::image_barrier(rec.cmd(), image.handle(), VK_IMAGE_ASPECT_COLOR_BIT, VK_PIPELINE_STAGE_2_NONE, 0,
                      VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_READ_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                      VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL);
        copy_to_buffer(rec.cmd(), image, buffer);
        ASSERT_EQ(counter->total(), 0u) << "the first copy is valid";
        copy_to_buffer(rec.cmd(), image, buffer);  // the same bytes again, no barrier: a hazard
        rec.end();
    }
    print_ids("unsynchronized second write", *counter);
    EXPECT_GT(ctx->message_count(), 0u) << "synchronization validation is off or not working";
    EXPECT_TRUE(any_id(*counter, "SYNC-HAZARD-WRITE-AFTER-WRITE"));
}

// Allocation callbacks that remember what is live, so the object the test leaks on purpose is
// freed by the test after the device is gone (nothing real leaks under LeakSanitizer).
struct TrackingAllocator {
    std::map<void*, std::size_t> live;  // pointer -> size

    static void* allocate(void* self, std::size_t size, std::size_t alignment, VkSystemAllocationScope) {
        const std::size_t align = std::max<std::size_t>(alignment, alignof(std::max_align_t));
        void* p = std::aligned_alloc(align, (size + align - 1) / align * align);
        if (p) static_cast<TrackingAllocator*>(self)->live[p] = size;
        return p;
    }
    static void release(void* self, void* p) {
        if (!p) return;
        static_cast<TrackingAllocator*>(self)->live.erase(p);
        std::free(p);
    }
    static void* reallocate(void* self, void* old, std::size_t size, std::size_t alignment,
                            VkSystemAllocationScope scope) {
        if (!old) return allocate(self, size, alignment, scope);
        if (size == 0) {
            release(self, old);
            return nullptr;
        }
        void* p = allocate(self, size, alignment, scope);
        if (!p) return nullptr;
        std::memcpy(p, old, std::min(size, static_cast<TrackingAllocator*>(self)->live.at(old)));
        release(self, old);
        return p;
    }
    VkAllocationCallbacks callbacks() {
        VkAllocationCallbacks cb{};
        cb.pUserData = this;
        cb.pfnAllocation = &allocate;
        cb.pfnReallocation = &reallocate;
        cb.pfnFree = &release;
        return cb;
    }
    ~TrackingAllocator() {
        for (const auto& entry : live) std::free(entry.first);
    }
};

TEST(ValidationControl, ObjectLeftAliveIsReportedAtDeviceDestruction) {
    auto ctx = make_context();
    const auto counter = ctx->message_counter();
    TrackingAllocator allocator;
    const VkAllocationCallbacks cb = allocator.callbacks();
    // An event: lavapipe allocates it from pAllocator only, so the test frees all of it.
    VkEventCreateInfo info{VK_STRUCTURE_TYPE_EVENT_CREATE_INFO};
    VkEvent leaked = VK_NULL_HANDLE;
    ASSERT_EQ(vkCreateEvent(ctx->device(), &info, &cb, &leaked), VK_SUCCESS);
    ASSERT_EQ(counter->total(), 0u);

    ctx.reset();  // vkDestroyDevice with the event still alive; the counter outlives the Context
    print_ids("event not destroyed", *counter);
    EXPECT_GT(counter->total(), 0u) << "the layer did not report an object alive at vkDestroyDevice";
    EXPECT_TRUE(any_id(*counter, "VUID-vkDestroyDevice-device-00378"));
}

}  // namespace
}  // namespace lambert
