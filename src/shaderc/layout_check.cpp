#include "shaderc/layout_check.hpp"

#include <cstddef>

#include "render/gpu_interface.hpp"
#include "render/shader_features.hpp"

namespace lambert::shaderc {
namespace {

// One member of a C++ mirror struct, named as in GLSL.
struct CppMember {
    std::string_view name;
    uint32_t offset;
    uint32_t size;
};

#define LAMBERT_CPP_MEMBER(Struct, member) \
    CppMember{#member, static_cast<uint32_t>(offsetof(Struct, member)), static_cast<uint32_t>(sizeof(Struct::member))}

const CppMember kDrawMembers[] = {
    LAMBERT_CPP_MEMBER(DrawConstants, model),
    LAMBERT_CPP_MEMBER(DrawConstants, color),
    LAMBERT_CPP_MEMBER(DrawConstants, normal_matrix),
    // MATERIALS == 1: the colour slot's first 4 bytes hold the uint32 material index.
    CppMember{"material", static_cast<uint32_t>(offsetof(DrawConstants, color)), 4},
};
const CppMember kFrameMembers[] = {
    LAMBERT_CPP_MEMBER(FrameUniforms, view_proj),
    LAMBERT_CPP_MEMBER(FrameUniforms, ambient),
    LAMBERT_CPP_MEMBER(FrameUniforms, viewer_axis),
};
#undef LAMBERT_CPP_MEMBER

const CppMember* find(std::span<const CppMember> table, std::string_view name) {
    for (const CppMember& m : table)
        if (m.name == name) return &m;
    return nullptr;
}

// Where to report a problem of the whole block: its first member, else the shader itself.
Diagnostic at_block(const Block& b, const std::string& top, std::string message) {
    if (!b.members.empty() && !b.members.front().file.empty())
        return {b.members.front().file, b.members.front().line, std::move(message), true};
    return {top, 0, std::move(message), true};
}

Diagnostic at_member(const BlockMember& m, const std::string& top, std::string message) {
    if (m.file.empty()) return {top, 0, std::move(message), true};
    return {m.file, m.line, std::move(message), true};
}

// Each member of `b` must exist in `table` at the same offset with the same size. Members the
// C++ struct has and the shader leaves out are fine: variants declare only what they use.
void compare_members(const Block& b, std::span<const CppMember> table, std::string_view cpp_struct,
                     std::string_view what, const std::string& top, std::vector<Diagnostic>& out) {
    for (const BlockMember& m : b.members) {
        const std::string glsl = std::string(what) + " '" + b.name + "." + m.name + "'";
        const std::string cpp = std::string("C++ ").append(cpp_struct) + "::" + m.name;
        const CppMember* c = find(table, m.name);
        if (!c) {
            out.push_back(at_member(m, top, glsl + " has no counterpart in C++ " + std::string(cpp_struct)));
            continue;
        }
        if (m.offset != c->offset)
            out.push_back(at_member(m, top, glsl + " is at offset " + std::to_string(m.offset) + ", " + cpp + " at " +
                                                std::to_string(c->offset)));
        if (m.size != c->size)
            out.push_back(at_member(m, top, glsl + " is " + std::to_string(m.size) + " bytes, " + cpp + " is " +
                                                std::to_string(c->size)));
    }
}

void check_push_constants(const Block& b, const LayoutRules& rules, const std::string& top,
                          std::vector<Diagnostic>& out) {
    if (b.size > rules.push_constant_limit) {
        const BlockMember* first_over = nullptr;
        for (const BlockMember& m : b.members)
            if (m.offset + m.size > rules.push_constant_limit && (!first_over || m.offset < first_over->offset))
                first_over = &m;
        const std::string msg = "push-constant block '" + b.name + "' is " + std::to_string(b.size) +
                                " bytes, beyond " + rules.limit_source;
        if (first_over)
            out.push_back(at_member(*first_over, top,
                                    msg + ": member '" + first_over->name + "' ends at byte " +
                                        std::to_string(first_over->offset + first_over->size)));
        else
            out.push_back(at_block(b, top, msg));
    }
    if (rules.lambert_structs) compare_members(b, kDrawMembers, "DrawConstants", "push constant", top, out);
}

void check_uniform_block(const Block& b, const std::string& top, std::vector<Diagnostic>& out) {
    const bool frame_slot = b.set == 0 && b.binding == LAMBERT_FRAME_BINDING;
    if (!frame_slot) {
        out.push_back(at_block(b, top,
                               "uniform block '" + b.name + "' (set " + std::to_string(b.set) + ", binding " +
                                   std::to_string(b.binding) + ") has no C++ counterpart: lambert binds only "
                                   "FrameUniforms, at set 0, binding " + std::to_string(LAMBERT_FRAME_BINDING)));
        return;
    }
    if (b.size > sizeof(FrameUniforms))
        out.push_back(at_block(b, top,
                               "uniform block '" + b.name + "' is " + std::to_string(b.size) +
                                   " bytes, C++ FrameUniforms only " + std::to_string(sizeof(FrameUniforms))));
    compare_members(b, kFrameMembers, "FrameUniforms", "uniform", top, out);
}

}  // namespace

LayoutRules generic_rules() { return LayoutRules{}; }

LayoutRules lambert_rules(std::string_view name) {
    LayoutRules rules;
    rules.lambert_structs = true;
    for (const PipelineShape& p : all_pipeline_shapes()) {
        if (name != p.modules.vertex && name != p.modules.fragment) continue;
        if (p.push_constant_bytes > kMaxPushConstantBytes)
            rules.errors.push_back("the '" + p.label + "' pipeline declares " + std::to_string(p.push_constant_bytes) +
                                   " bytes of push constants, beyond the 128 bytes Vulkan guarantees");
        if (p.push_constant_bytes < rules.push_constant_limit) {
            rules.push_constant_limit = p.push_constant_bytes;
            rules.limit_source = "the " + std::to_string(p.push_constant_bytes) + "-byte push-constant range of the '" +
                                 p.label + "' pipeline";
        }
    }
    return rules;
}

std::vector<Diagnostic> check_layout(std::span<const Block> blocks, const LayoutRules& rules,
                                     const std::string& top_file) {
    std::vector<Diagnostic> out;
    for (const std::string& e : rules.errors) out.push_back({top_file, 0, e, true});
    for (const Block& b : blocks) {
        if (b.kind == BlockKind::PushConstant)
            check_push_constants(b, rules, top_file, out);
        else if (rules.lambert_structs)
            check_uniform_block(b, top_file, out);
    }
    return out;
}

}  // namespace lambert::shaderc
