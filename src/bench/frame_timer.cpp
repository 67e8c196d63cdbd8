#include "bench/frame_timer.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "vk/check.hpp"
#include "vk/commands.hpp"
#include "vk/context.hpp"

namespace lambert::bench {

FrameTimer::FrameTimer(const vk::Context& ctx) : ctx_(ctx) {
    const VkDevice dev = ctx.device();
    pool_ = vk::create_command_pool(ctx);
    cmd_ = vk::allocate_command_buffer(ctx, pool_.get());
    fence_ = vk::create_fence(ctx);

    uint32_t count = 0;
    vkGetPhysicalDeviceQueueFamilyProperties(ctx.physical_device(), &count, nullptr);
    std::vector<VkQueueFamilyProperties> families(count);
    vkGetPhysicalDeviceQueueFamilyProperties(ctx.physical_device(), &count, families.data());
    const uint32_t bits = families.at(ctx.queue_family()).timestampValidBits;
    const float period = ctx.properties().limits.timestampPeriod;
    if (bits > 0 && period > 0.0f) {
        timestamp_mask_ = bits >= 64 ? std::numeric_limits<uint64_t>::max() : (uint64_t(1) << bits) - 1;
        ns_per_tick_ = double(period);
        VkQueryPoolCreateInfo qi{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
        qi.queryType = VK_QUERY_TYPE_TIMESTAMP;
        qi.queryCount = 2;
        VkQueryPool queries = VK_NULL_HANDLE;
        VK_CHECK(vkCreateQueryPool(dev, &qi, nullptr, &queries));
        queries_ = vk::Unique<VkQueryPool, vkDestroyQueryPool>(dev, queries);
    }
}

FrameTime FrameTimer::frame(FrameImages& images, Renderer& renderer, const Camera& camera, bool readback) {
    VK_CHECK(vkResetCommandBuffer(cmd_, 0));
    VkCommandBufferBeginInfo bi{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    bi.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    VK_CHECK(vkBeginCommandBuffer(cmd_, &bi));
    if (queries_) {
        vkCmdResetQueryPool(cmd_, queries_.get(), 0, 2);
        vkCmdWriteTimestamp2(cmd_, VK_PIPELINE_STAGE_2_TOP_OF_PIPE_BIT, queries_.get(), 0);
    }
    images.record_render(cmd_, renderer, 0, camera);
    if (readback) images.record_readback(cmd_);
    if (queries_) vkCmdWriteTimestamp2(cmd_, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, queries_.get(), 1);
    VK_CHECK(vkEndCommandBuffer(cmd_));

    VkCommandBufferSubmitInfo cbi{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
    cbi.commandBuffer = cmd_;
    VkSubmitInfo2 si{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
    si.commandBufferInfoCount = 1;
    si.pCommandBufferInfos = &cbi;
    const VkFence fence = fence_.get();
    VK_CHECK(vkResetFences(ctx_.device(), 1, &fence));
    const auto start = std::chrono::steady_clock::now();
    VK_CHECK(vkQueueSubmit2(ctx_.queue(), 1, &si, fence));
    VK_CHECK(vkWaitForFences(ctx_.device(), 1, &fence, VK_TRUE, UINT64_MAX));
    FrameTime t;
    t.wall_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();

    if (queries_) {
        uint64_t ticks[2] = {0, 0};
        VK_CHECK(vkGetQueryPoolResults(ctx_.device(), queries_.get(), 0, 2, sizeof ticks, ticks, sizeof(uint64_t),
                                       VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT));
        t.gpu_ms = double((ticks[1] - ticks[0]) & timestamp_mask_) * ns_per_tick_ * 1e-6;
    }
    return t;
}

FrameTimes FrameTimer::run(FrameImages& images, Renderer& renderer, const Camera& camera, int warmup, int frames,
                           bool readback) {
    for (int i = 0; i < warmup; ++i) frame(images, renderer, camera, readback);
    FrameTimes t;
    for (int i = 0; i < frames; ++i) {
        const FrameTime f = frame(images, renderer, camera, readback);
        t.wall_ms.push_back(f.wall_ms);
        if (queries_) t.gpu_ms.push_back(f.gpu_ms);
    }
    return t;
}

double median(std::vector<double> values) {
    if (values.empty()) return std::numeric_limits<double>::quiet_NaN();
    std::sort(values.begin(), values.end());
    const std::size_t m = values.size() / 2;
    return values.size() % 2 ? values[m] : 0.5 * (values[m - 1] + values[m]);
}

}  // namespace lambert::bench
