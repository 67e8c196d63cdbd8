// `lambert check-shaders [FILES...]`: compiles lambert's GLSL sources again at run time, with
// the glslang library, for every variant the build embeds; validates the SPIR-V with
// SPIRV-Tools; and checks the push-constant and Frame uniform layouts against the C++ structs.
// Other files are compiled once, without defines, and checked against Vulkan's 128-byte
// push-constant guarantee only. This reads GLSL from disk on purpose; the renderer never does.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <system_error>
#include <vector>

#include <CLI/CLI.hpp>
#include <lambert/shader_sources.hpp>

#include "app/commands.hpp"
#include "app/data_dirs.hpp"
#include "app/exit_codes.hpp"
#include "shaderc/glsl_compiler.hpp"
#include "shaderc/layout_check.hpp"
#include "shaderc/spirv_check.hpp"

namespace lambert {
namespace {

namespace fs = std::filesystem;
using namespace lambert::shaderc;

struct CheckArgs {
    std::vector<std::string> files;  // empty: every shader in the shader folder
    std::string shader_dir;          // empty: found by find_data_dir("shaders") (app/data_dirs.hpp)
    std::string as;                  // check every file as this variant of lambert's
};

// One compile: a file as one variant (or, for a foreign file, once as itself).
struct Unit {
    fs::path file;      // as shown in messages
    std::string label;  // variant name ("full_vert"), or the stage name for a foreign file
    std::optional<Stage> stage;
    std::vector<Define> defines;
    LayoutRules rules;
};

// `p` relative to the current folder when it lies below it, else as it is.
fs::path display_path(const fs::path& p) {
    std::error_code ec;
    const fs::path cwd = fs::current_path(ec);
    if (ec || !p.is_absolute()) return p.lexically_normal();
    const fs::path rel = p.lexically_normal().lexically_relative(cwd);
    if (rel.empty() || *rel.begin() == "..") return p.lexically_normal();
    return rel;
}

Unit variant_unit(const fs::path& file, const ShaderVariantSource& v) {
    return {display_path(file), std::string(v.name), stage_from_name(v.stage), parse_defines(v.defines),
            lambert_rules(v.name)};
}

Unit foreign_unit(const fs::path& file) {
    Unit u{display_path(file), "", stage_from_extension(file), {}, generic_rules()};
    u.label = u.stage ? std::string(stage_name(*u.stage)) : "?";
    return u;
}

// The variants built from `file` (same file on disk as a VARIANTS source), in VARIANTS order.
// Without a shader folder no file is one of lambert's: each is checked once as itself.
std::vector<Unit> units_for(const fs::path& file, const std::optional<fs::path>& shader_dir) {
    std::vector<Unit> units;
    for (const ShaderVariantSource& v : shader_variant_sources()) {
        if (!shader_dir) break;
        const fs::path source = *shader_dir / v.source;
        std::error_code ec;  // equivalent() fails for a missing file: then compare the names
        if (fs::equivalent(file, source, ec) || file.lexically_normal() == source.lexically_normal())
            units.push_back(variant_unit(file, v));
    }
    if (units.empty()) units.push_back(foreign_unit(file));
    return units;
}

// Every file with a shader-stage extension under `dir`, plus every VARIANTS source (so a
// missing one is reported), sorted. .glsl files are include-only and are checked through the
// shaders that include them.
std::vector<fs::path> default_files(const fs::path& dir, std::vector<std::string>& errors) {
    std::vector<fs::path> files;
    std::error_code ec;
    for (fs::recursive_directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec))
        if (it->is_regular_file() && stage_from_extension(it->path())) files.push_back(it->path().lexically_normal());
    if (ec) errors.push_back(display_path(dir).string() + ": cannot list the shader folder: " + ec.message());
    for (const ShaderVariantSource& v : shader_variant_sources()) {
        const fs::path p = (dir / v.source).lexically_normal();
        if (std::find(files.begin(), files.end(), p) == files.end()) files.push_back(p);
    }
    std::sort(files.begin(), files.end());
    return files;
}

// Compiles, validates and layout-checks one unit; prints its lines. True when it passed.
bool run_unit(const Unit& u) {
    const std::string file = u.file.string();
    std::vector<Diagnostic> diags;
    if (!u.stage) {
        diags.push_back({file, 0, "cannot tell the shader stage from the extension (.vert, .frag, .comp, .geom, "
                                  ".tesc, .tese, .mesh, .task, .rgen, ...)", true});
    } else {
        CompileResult r = compile(u.file, *u.stage, u.defines);
        diags = std::move(r.diagnostics);
        if (r.ok()) {
            for (std::string& problem : validate_spirv(r.spirv))
                diags.push_back({file, 0, "spirv-val: " + problem, true});
            for (Diagnostic& d : check_layout(r.blocks, u.rules, file)) diags.push_back(std::move(d));
        } else if (std::none_of(diags.begin(), diags.end(), [](const Diagnostic& d) { return d.error; })) {
            diags.push_back({file, 0, "no SPIR-V was produced", true});
        }
    }
    bool failed = false;
    for (const Diagnostic& d : diags) {
        failed = failed || d.error;
        const std::string where = d.file == file ? u.label : u.label + ", from " + file;
        std::printf("%s [%s]\n", format(d).c_str(), where.c_str());
    }
    if (!failed) std::printf("%s [%s]: ok\n", file.c_str(), u.label.c_str());
    return !failed;
}

int run_check_shaders(const CheckArgs& args) {
    std::optional<fs::path> shader_dir;
    std::string not_found;  // why shader_dir is empty
    if (!args.shader_dir.empty()) {
        shader_dir = args.shader_dir;
    } else {
        const DataLookup lookup = find_data_dir("shaders");
        shader_dir = lookup.found;
        if (!shader_dir) not_found = "lambert's shader sources were not found (" + lookup.tried_text() + ")";
    }
    const ShaderVariantSource* as = nullptr;
    if (!args.as.empty()) {
        std::string known;
        for (const ShaderVariantSource& v : shader_variant_sources()) {
            if (v.name == args.as) as = &v;
            known += (known.empty() ? "" : ", ") + std::string(v.name);
        }
        if (!as) {
            std::fprintf(stderr, "lambert: --as: '%s' is not one of lambert's shader variants (%s)\n", args.as.c_str(),
                         known.c_str());
            return kExitUsage;
        }
    }

    // Without FILES the shader folder is what is checked; with FILES it only tells lambert's own.
    if (!shader_dir && args.files.empty()) {
        std::fprintf(stderr, "lambert: check-shaders: %s; pass --shader-dir DIR\n", not_found.c_str());
        return kExitInput;  // nothing to compile: the sources are missing, no shader failed
    }
    if (!shader_dir && !as)
        std::printf("note: %s: every file is checked once without defines, as a foreign file\n", not_found.c_str());

    std::vector<std::string> errors;
    std::vector<Unit> units;
    if (as) {
        if (args.files.empty()) units.push_back(variant_unit(*shader_dir / as->source, *as));
        for (const std::string& f : args.files) units.push_back(variant_unit(f, *as));
    } else {
        const std::vector<fs::path> files =
            args.files.empty() ? default_files(*shader_dir, errors) : std::vector<fs::path>(args.files.begin(), args.files.end());
        for (const fs::path& f : files)
            for (Unit& u : units_for(f, shader_dir)) units.push_back(std::move(u));
    }

    // A file (or folder) that is not there is an input problem (exit 3), not a shader that
    // failed to compile (exit 7): nothing is compiled then.
    for (const std::string& f : args.files) {
        std::error_code ec;
        if (!fs::is_regular_file(f, ec)) errors.push_back(display_path(f).string() + ": no such file (or not a regular file)");
    }
    if (!errors.empty()) {
        for (const std::string& e : errors) std::printf("%s\n", e.c_str());
        std::printf("0 ok, %d missing: nothing was compiled\n", static_cast<int>(errors.size()));
        return kExitInput;
    }
    int ok = 0, failed = 0;
    for (const Unit& u : units) (run_unit(u) ? ok : failed) += 1;
    std::printf("%d ok, %d failed\n", ok, failed);
    return failed == 0 ? kExitOk : kExitShader;
}

}  // namespace

Action add_check_shaders_command(CLI::App& app) {
    auto args = std::make_shared<CheckArgs>();
    CLI::App* cmd = app.add_subcommand(
        "check-shaders", "Compile the GLSL shaders for every variant, validate the SPIR-V, check layouts against C++");
    cmd->add_option("files", args->files,
                    "Shader files to check (default: every shader in the shader folder). lambert's own sources are "
                    "checked as each of their variants, others once without defines (stage from the extension)");
    const DataLookup lookup = find_data_dir("shaders");
    cmd->add_option("--shader-dir", args->shader_dir,
                    "Folder of lambert's shader sources (default: the installed share/lambert/shaders next to the "
                    "binary, or the source tree's shaders/ for a build-tree binary)")
        ->default_str(lookup.found ? lookup.found->string() : "not found: " + lookup.tried_text());
    cmd->add_option("--as", args->as,
                    "Check the files as this variant of lambert's (e.g. full_vert): its stage, defines and the C++ "
                    "layouts");
    return [args] { return run_check_shaders(*args); };
}

}  // namespace lambert
