// SPIR-V validation with SPIRV-Tools (the library behind spirv-val), for the Vulkan 1.3 target
// environment: what a driver is entitled to assume about a module lambert hands it.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace lambert::shaderc {

// Validates `words` for SPV_ENV_VULKAN_1_3. Returns the validator's messages, one string per
// problem (multi-line messages joined with "; "), prefixed by the word index when known; empty
// means valid. An empty module is reported as a problem, not accepted.
std::vector<std::string> validate_spirv(std::span<const uint32_t> words);

}  // namespace lambert::shaderc
