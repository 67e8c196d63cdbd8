#include "bench/perf_run.hpp"

#include <memory>

#include "bench/frame_timer.hpp"
#include "bench/perf_batch.hpp"
#include "bench/perf_encode.hpp"
#include "bench/perf_frames.hpp"
#include "bench/perf_goals.hpp"
#include "bench/perf_peers.hpp"
#include "bench/perf_prep.hpp"
#include "bench/perf_report.hpp"
#include "bench/perf_sizes.hpp"
#include "render/frame_images.hpp"
#include "vk/context.hpp"

namespace lambert::bench {

uint32_t run_perf_bench(const PerfOptions& o, PerfResult& result, std::FILE* log) {
    const bool all = !o.terms_only && !o.msaa_only && !o.encode_only && !o.batch_only && !o.sizes_only && !o.capture_only &&
                     !o.prep_only && !o.bunny_only;
    if (all || o.prep_only) run_prep_rows(o, result, log);  // whole processes, before this one holds a device
    if (all) run_load_rows(o, result, log);
    std::shared_ptr<const vk::MessageCounter> messages;
    if (o.prep_only) {
        write_perf_csv(o.out / "perf.csv", result);
        write_perf_markdown(o.out / "perf.md", result);
        for (const std::string& s : result.skipped) std::fprintf(log, "skipped: %s\n", s.c_str());
        return 0;
    }
    {
        vk::ContextOptions co;
        co.validation = o.validation;
        co.device_name = o.device;
        vk::Context ctx(co);
        check_extent(ctx, o.size);
        result.device = ctx.properties().deviceName;
        result.timing_method = FrameTimer(ctx).has_timestamps()
                                   ? "Vulkan timestamp queries (vkCmdWriteTimestamp2 at the start of the command buffer "
                                     "and after the readback copy)"
                                   : "none: the queue has no timestamps (CPU wall time only)";
        std::fprintf(log, "device: %s%s\n", result.device.c_str(), ctx.validation_enabled() ? ", validation layer on" : "");
        if (all || o.bunny_only) run_frame_rows(ctx, o, result, log);
        if (all || o.terms_only) run_term_rows(ctx, o, result, log);
        if (all || o.msaa_only) run_msaa_rows(ctx, o, result, log);
        if (all || o.encode_only) run_encode_rows(ctx, o, result, log);
        if (all || o.sizes_only) run_size_rows(ctx, o, result, log);
        if (all || o.capture_only) run_capture_rows(ctx, o, result, log);
        messages = ctx.message_counter();
    }  // messages sent while the device is destroyed count too
    if (all || o.bunny_only) run_peer_rows(o, result, log);
    if (all || o.batch_only) run_batch_rows(o, result, log);
    if (all || o.capture_only || o.bunny_only) add_goal_rows(o, result, log);
    write_perf_csv(o.out / "perf.csv", result);
    write_perf_markdown(o.out / "perf.md", result);
    for (const std::string& s : result.skipped) std::fprintf(log, "skipped: %s\n", s.c_str());
    return messages->total();
}

}  // namespace lambert::bench
