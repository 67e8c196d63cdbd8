// GLSL -> SPIR-V at run time with the glslang library, for Vulkan 1.3 (SPIR-V 1.6), the same
// settings as the build's `glslangValidator --target-env vulkan1.3`. Used by
// `lambert check-shaders` and meant for run-time shader reload. No glslang type appears in this
// header: results are plain data that outlive the compiler.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace lambert::shaderc {

enum class Stage { Vertex, TessControl, TessEvaluation, Geometry, Fragment, Compute,
                   Task, Mesh, RayGen, Intersect, AnyHit, ClosestHit, Miss, Callable };

// glslangValidator's stage names, which are also the file extensions: "vert", "frag", "comp"...
std::optional<Stage> stage_from_name(std::string_view name);
std::optional<Stage> stage_from_extension(const std::filesystem::path& file);  // ".vert" -> Vertex
std::string_view stage_name(Stage stage);

// A preprocessor definition given to the compiler, as `#define name value`.
struct Define {
    std::string name;
    std::string value;
};
// Parses "A=1,B=2" (the VARIANTS list's format; "B" alone defines B as 1). Empty -> none.
std::vector<Define> parse_defines(std::string_view comma_separated);

// One compiler message. `file` is the path as the compiler named it (the display path given to
// compile(), or an included file resolved from it); line 0 means "no line" (e.g. a link error).
struct Diagnostic {
    std::string file;
    int line = 0;
    std::string message;
    bool error = true;  // false: a warning, which does not fail the compile
};
// "file:line: message" ("file: message" without a line); warnings get "warning: " before the
// message.
std::string format(const Diagnostic& d);

// A top-level member of a reflected block, laid out by glslang (std140/std430/scalar rules).
struct BlockMember {
    std::string name;
    uint32_t offset = 0;  // bytes from the block start
    uint32_t size = 0;    // bytes, arrays included
    std::string file;     // where the member is declared (may be an included file)
    int line = 0;
};

enum class BlockKind { Uniform, PushConstant };

// A uniform or push-constant block that the linked shader uses.
struct Block {
    std::string name;  // the block name (`Frame`), not the instance name (`frame`)
    BlockKind kind = BlockKind::Uniform;
    int set = -1;      // descriptor set and binding; -1 when not declared (push constants)
    int binding = -1;
    uint32_t size = 0;  // bytes: the end of the last member (no tail padding)
    std::vector<BlockMember> members;  // in declaration order
};

struct CompileResult {
    std::vector<uint32_t> spirv;  // empty when compilation failed
    std::vector<Diagnostic> diagnostics;
    std::vector<Block> blocks;
    bool ok() const { return !spirv.empty(); }
};

// Compiles the GLSL file `source` as `stage` with `defines` placed before the source (after
// #version). Diagnostics name the file by `source` as given, so pass the path to be shown (a
// relative path is resolved against the current directory). `#include "x"` (with
// GL_GOOGLE_include_directive) is resolved relative to the folder of the file that contains it;
// <x> includes are not supported. Never throws for a bad shader or unreadable file: those are
// diagnostics. Safe to call repeatedly; glslang's process state is set up on the first call.
CompileResult compile(const std::filesystem::path& source, Stage stage, std::span<const Define> defines);

}  // namespace lambert::shaderc
