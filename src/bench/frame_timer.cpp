#include "bench/frame_timer.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "vk/check.hpp"
#include "vk/context.hpp"

namespace lambert::bench {

FrameTimer::FrameTimer(const vk::Context& ctx) : ctx_(ctx) {
    const VkDevice dev = ctx.device();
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

void FrameTimer::begin_commands(VkCommandBuffer cmd) {
    if (!queries_) return;
    vkCmdResetQueryPool(cmd, queries_.get(), 0, 2);
    vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_TOP_OF_PIPE_BIT, queries_.get(), 0);
}

void FrameTimer::end_commands(VkCommandBuffer cmd) {
    if (queries_) vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, queries_.get(), 1);
}

void FrameTimer::submitting(uint64_t) { submitted_at_ = std::chrono::steady_clock::now(); }

void FrameTimer::completed(uint64_t) {
    last_ = {};
    last_.wall_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - submitted_at_).count();
    if (queries_) {
        uint64_t ticks[2] = {0, 0};
        VK_CHECK(vkGetQueryPoolResults(ctx_.device(), queries_.get(), 0, 2, sizeof ticks, ticks, sizeof(uint64_t),
                                       VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT));
        last_.gpu_ms = double((ticks[1] - ticks[0]) & timestamp_mask_) * ns_per_tick_ * 1e-6;
    }
}

FrameTime FrameTimer::frame(FrameLoop& loop, Renderer& renderer, const Camera& camera) {
    loop.render(renderer, camera, this);
    return last_;
}

FrameTimes FrameTimer::run(FrameLoop& loop, Renderer& renderer, const Camera& camera, int warmup, int frames) {
    for (int i = 0; i < warmup; ++i) frame(loop, renderer, camera);
    FrameTimes t;
    for (int i = 0; i < frames; ++i) {
        const FrameTime f = frame(loop, renderer, camera);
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
