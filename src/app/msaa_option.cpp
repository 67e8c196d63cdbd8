#include "app/msaa_option.hpp"

#include <stdexcept>

#include <CLI/CLI.hpp>

#include "render/frame_images.hpp"

namespace lambert {

void add_msaa_option(CLI::App& cmd, uint32_t& samples) {
    cmd.add_option("--msaa", samples,
                   "Anti-aliasing: samples per pixel, 1 (off), 2, 4 or 8 (as far as the device supports them)")
        ->capture_default_str()
        ->check(CLI::IsMember({1u, 2u, 4u, 8u}));
}

std::optional<std::string> msaa_refusal(const vk::Context& ctx, uint32_t samples) {
    try {
        check_samples(ctx, sample_bits(samples));
    } catch (const std::invalid_argument& e) {
        return std::string("--msaa ") + std::to_string(samples) + ": " + e.what();
    }
    return std::nullopt;
}

}  // namespace lambert
