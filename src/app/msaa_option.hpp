// --msaa N (render, render --frames, view): samples per pixel of the frame images. 1 (the
// default) renders single-sampled as before; 2, 4 or 8 render multisampled colour and depth and
// resolve (average) them into the image that is read back or shown (render/frame_images.hpp).
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include <vulkan/vulkan.h>

namespace CLI { class App; }

namespace lambert {

namespace vk { class Context; }

// Registers --msaa on `cmd`; CLI11 refuses any value other than 1, 2, 4 or 8 (exit 2).
void add_msaa_option(CLI::App& cmd, uint32_t& samples);

// The message for --msaa `samples` on a device that cannot render it (it names the device and
// the counts it supports), or nullopt when it can. Asked before any pipeline is built.
std::optional<std::string> msaa_refusal(const vk::Context& ctx, uint32_t samples);

inline VkSampleCountFlagBits sample_bits(uint32_t samples) { return static_cast<VkSampleCountFlagBits>(samples); }

}  // namespace lambert
