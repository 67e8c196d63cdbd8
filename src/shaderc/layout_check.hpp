// Checks the memory layout the shaders declare against the C++ side, by reflection: the blocks
// come from glslang's reflection of the linked shader (see reflect_blocks in glsl_compiler.cpp:
// TProgram::buildReflection for the live blocks and their sizes, glslang's layout rules for each
// member's offset and size); the C++ side is sizeof/offsetof of lambert::FrameUniforms and
// lambert::DrawConstants plus the push-constant ranges of the pipelines (render/variant.hpp).
// glslang reflection was chosen over parsing the SPIR-V ourselves because it keeps each member's
// source file and line, so a mismatch points at the declaration that is wrong.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "shaderc/glsl_compiler.hpp"

namespace lambert::shaderc {

// Vulkan's guaranteed minimum of maxPushConstantsSize: what lambert may rely on everywhere.
inline constexpr uint32_t kMaxPushConstantBytes = 128;

struct LayoutRules {
    uint32_t push_constant_limit = kMaxPushConstantBytes;  // bytes a push-constant block may span
    std::string limit_source = "the 128 bytes Vulkan guarantees (maxPushConstantsSize)";
    bool lambert_structs = false;  // compare members with FrameUniforms / DrawConstants
    std::vector<std::string> errors;  // problems of the C++ side itself (a range over 128 bytes)
};

// A shader that is not one of lambert's: only the 128-byte push-constant guarantee applies.
LayoutRules generic_rules();

// The rules for lambert's shader variant `name` (an embedded SPIR-V name such as "full_vert"):
// the C++ structs, and the smallest push-constant range among the pipelines that use it.
LayoutRules lambert_rules(std::string_view name);

// Every layout problem of `blocks` under `rules`, located at the member that is wrong (or at
// `top_file` when there is no better place). Empty when the layout is right.
std::vector<Diagnostic> check_layout(std::span<const Block> blocks, const LayoutRules& rules,
                                     const std::string& top_file);

}  // namespace lambert::shaderc
