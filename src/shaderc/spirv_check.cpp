#include "shaderc/spirv_check.hpp"

#include <spirv-tools/libspirv.hpp>

namespace lambert::shaderc {
namespace {

// One line: the validator ends its messages with the offending instruction on extra lines.
std::string one_line(const char* message) {
    std::string out;
    for (const char* p = message ? message : ""; *p; ++p) {
        if (*p == '\n') {
            if (p[1] != '\0') out += "; ";
        } else {
            out += *p;
        }
    }
    return out;
}

}  // namespace

std::vector<std::string> validate_spirv(std::span<const uint32_t> words) {
    if (words.empty()) return {"empty SPIR-V module"};
    std::vector<std::string> problems;
    spvtools::SpirvTools tools(SPV_ENV_VULKAN_1_3);
    tools.SetMessageConsumer([&problems](spv_message_level_t level, const char*, const spv_position_t& pos,
                                         const char* message) {
        if (level > SPV_MSG_ERROR) return;  // warnings and infos do not make a module invalid
        std::string text = one_line(message);
        if (pos.index > 0) text = std::string("word ") + std::to_string(pos.index) + ": " + text;
        problems.push_back(std::move(text));
    });
    if (!tools.Validate(words.data(), words.size()) && problems.empty())
        problems.emplace_back("SPIRV-Tools rejected the module without a message");
    return problems;
}

}  // namespace lambert::shaderc
