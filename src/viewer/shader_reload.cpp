#include "viewer/shader_reload.hpp"

#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include <lambert/shader_sources.hpp>

#include "render/renderer.hpp"
#include "shaderc/glsl_compiler.hpp"
#include "shaderc/spirv_check.hpp"

namespace lambert {
namespace {

const ShaderVariantSource* find_source(std::string_view name) {
    for (const ShaderVariantSource& s : shader_variant_sources())
        if (s.name == name) return &s;
    return nullptr;
}

// The SPIR-V of one variant shader, or nullopt after printing why not.
std::optional<std::vector<uint32_t>> compile_variant(std::string_view name, const std::filesystem::path& dir) {
    const ShaderVariantSource* src = find_source(name);
    if (!src) {
        std::fprintf(stderr, "lambert: no shader source known for variant %.*s\n", int(name.size()), name.data());
        return std::nullopt;
    }
    const auto stage = shaderc::stage_from_name(src->stage);
    const std::vector<shaderc::Define> defines = shaderc::parse_defines(src->defines);
    shaderc::CompileResult r = shaderc::compile(dir / src->source, *stage, defines);
    for (const shaderc::Diagnostic& d : r.diagnostics) std::fprintf(stderr, "%s\n", shaderc::format(d).c_str());
    if (!r.ok()) return std::nullopt;
    const std::vector<std::string> problems = shaderc::validate_spirv(r.spirv);
    for (const std::string& p : problems)
        std::fprintf(stderr, "%s [%.*s]: invalid SPIR-V: %s\n", (dir / src->source).c_str(), int(name.size()), name.data(),
                     p.c_str());
    if (!problems.empty()) return std::nullopt;
    return std::move(r.spirv);
}

}  // namespace

bool reload_shaders(Renderer& renderer, const std::filesystem::path& shader_dir) {
    const ModulePair v = shader_modules(renderer.features().features);
    std::map<std::string, std::vector<uint32_t>> fresh;
    for (const char* name : {v.vertex, v.fragment}) {
        auto words = compile_variant(name, shader_dir);
        if (!words) {
            std::fprintf(stderr, "lambert: shader reload failed; the last good pipeline keeps running\n");
            return false;
        }
        fresh[name] = std::move(*words);
    }
    try {
        renderer.set_spirv_overrides(std::move(fresh));
    } catch (const std::exception& e) {
        std::fprintf(stderr, "lambert: the reloaded shaders do not make a pipeline (%s); keeping the last good one\n",
                     e.what());
        return false;
    }
    std::printf("lambert: reloaded shaders %s + %s from %s\n", v.vertex, v.fragment, shader_dir.c_str());
    return true;
}

}  // namespace lambert
