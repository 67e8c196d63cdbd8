#include "shaderc/glsl_compiler.hpp"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <map>
#include <memory>
#include <sstream>
#include <type_traits>
#include <utility>

// glslang headers are outside the project's warning set.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wconversion"
#pragma GCC diagnostic ignored "-Wshadow"
#pragma GCC diagnostic ignored "-Wold-style-cast"
#pragma GCC diagnostic ignored "-Wpedantic"
#pragma GCC diagnostic ignored "-Wnon-virtual-dtor"
#pragma GCC diagnostic ignored "-Woverloaded-virtual"
#pragma GCC diagnostic ignored "-Wnull-dereference"
#include <glslang/Include/Types.h>
#include <glslang/MachineIndependent/localintermediate.h>
#include <glslang/Public/ResourceLimits.h>
#include <glslang/Public/ShaderLang.h>
#include <glslang/SPIRV/GlslangToSpv.h>
#pragma GCC diagnostic pop

namespace lambert::shaderc {
namespace {

struct StageEntry {
    Stage stage;
    std::string_view name;
    EShLanguage language;
};
constexpr StageEntry kStages[] = {
    {Stage::Vertex, "vert", EShLangVertex},          {Stage::TessControl, "tesc", EShLangTessControl},
    {Stage::TessEvaluation, "tese", EShLangTessEvaluation}, {Stage::Geometry, "geom", EShLangGeometry},
    {Stage::Fragment, "frag", EShLangFragment},      {Stage::Compute, "comp", EShLangCompute},
    {Stage::Task, "task", EShLangTask},              {Stage::Mesh, "mesh", EShLangMesh},
    {Stage::RayGen, "rgen", EShLangRayGen},          {Stage::Intersect, "rint", EShLangIntersect},
    {Stage::AnyHit, "rahit", EShLangAnyHit},         {Stage::ClosestHit, "rchit", EShLangClosestHit},
    {Stage::Miss, "rmiss", EShLangMiss},             {Stage::Callable, "rcall", EShLangCallable},
};

const StageEntry& entry(Stage s) {
    for (const StageEntry& e : kStages)
        if (e.stage == s) return e;
    return kStages[0];  // unreachable: every enumerator is in the table
}

// glslang keeps per-process tables: set up once, torn down at exit.
class GlslangProcess {
public:
    GlslangProcess() { glslang::InitializeProcess(); }
    ~GlslangProcess() { glslang::FinalizeProcess(); }
    GlslangProcess(const GlslangProcess&) = delete;
    GlslangProcess& operator=(const GlslangProcess&) = delete;
};

struct FileCloser {
    void operator()(std::FILE* f) const { std::fclose(f); }
};

// The whole file, or an error text ("No such file or directory").
bool read_file(const std::filesystem::path& path, std::string& text, std::string& error) {
    std::unique_ptr<std::FILE, FileCloser> f(std::fopen(path.c_str(), "rb"));
    if (!f) {
        error = std::strerror(errno);
        return false;
    }
    text.clear();
    char buf[16384];
    std::size_t n;
    while ((n = std::fread(buf, 1, sizeof buf, f.get())) > 0) text.append(buf, n);
    if (std::ferror(f.get())) {
        error = std::strerror(errno);
        return false;
    }
    return true;
}

// Resolves `#include "x"` relative to the folder of the including file, as named in the
// diagnostics. Owns every text it hands to glslang until glslang releases it.
class FileIncluder final : public glslang::TShader::Includer {
public:
    IncludeResult* includeLocal(const char* header, const char* includer, std::size_t depth) override {
        failure_.clear();
        if (depth > kMaxDepth) {
            failure_ = std::string("includes nested deeper than ") + std::to_string(kMaxDepth) + " (an include cycle?)";
            return nullptr;
        }
        const std::filesystem::path path = (std::filesystem::path(includer).parent_path() / header).lexically_normal();
        std::string text, error;
        if (!read_file(path, text, error)) {
            failure_ = "cannot read " + path.string() + " (" + error + ")";  // glslang appends the name
            return nullptr;
        }
        return keep(path.string(), std::move(text));
    }

    // glslang asks here for <x>, and for "x" after includeLocal failed: report why, as a
    // failed result (empty name, the reason as its text).
    IncludeResult* includeSystem(const char* header, const char*, std::size_t) override {
        std::string why = failure_;
        if (why.empty()) why.append("<").append(header).append("> includes are not supported, use \"\"");
        failure_.clear();
        return keep("", std::move(why));
    }

    void releaseInclude(IncludeResult* result) override { owned_.erase(result); }

private:
    static constexpr std::size_t kMaxDepth = 32;

    IncludeResult* keep(std::string name, std::string text) {
        auto owned_text = std::make_unique<std::string>(std::move(text));
        auto result = std::make_unique<IncludeResult>(name, owned_text->data(), owned_text->size(), nullptr);
        IncludeResult* raw = result.get();
        owned_.emplace(raw, Owned{std::move(owned_text), std::move(result)});
        return raw;
    }

    struct Owned {
        std::unique_ptr<std::string> text;
        std::unique_ptr<IncludeResult> result;
    };
    std::map<const IncludeResult*, Owned> owned_;
    std::string failure_;  // why the last includeLocal failed, for includeSystem to report
};

std::string trim(std::string s) {
    const auto b = s.find_first_not_of(" \t\r");
    const auto e = s.find_last_not_of(" \t\r");
    return b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
}

// Splits "name:123: rest" at the first ":<digits>:"; false when there is no such location.
bool split_location(const std::string& s, std::string& file, int& line, std::string& rest) {
    for (std::size_t i = s.find(':'); i != std::string::npos; i = s.find(':', i + 1)) {
        std::size_t j = i + 1;
        while (j < s.size() && s[j] >= '0' && s[j] <= '9') ++j;
        if (j == i + 1 || j >= s.size() || s[j] != ':') continue;
        file = s.substr(0, i);
        line = std::stoi(s.substr(i + 1, j - i - 1));
        rest = trim(s.substr(j + 1));
        return true;
    }
    return false;
}

// glslang info logs: "ERROR: file:line: 'token' : message", "WARNING: ...", plus summary lines.
// Messages without a location are attributed to `top`.
void parse_info_log(const char* log, const std::string& top, std::vector<Diagnostic>& out) {
    std::istringstream in(log ? log : "");
    for (std::string raw; std::getline(in, raw);) {
        const std::string line = trim(raw);
        if (line.empty()) continue;
        Diagnostic d;
        std::string body = line;
        for (const char* prefix : {"ERROR: ", "INTERNAL ERROR: ", "UNIMPLEMENTED: "})
            if (line.rfind(prefix, 0) == 0) body = line.substr(std::strlen(prefix));
        if (line.rfind("WARNING: ", 0) == 0 || line.rfind("NOTE: ", 0) == 0) {
            d.error = false;
            body = line.substr(line.find(' ') + 1);
        }
        if (body.find("compilation errors.") != std::string::npos || body.find("compilation error.") != std::string::npos)
            continue;  // the summary: "2 compilation errors.  No code generated."
        if (!split_location(body, d.file, d.line, d.message)) {
            d.file = top;
            d.message = trim(body);
        }
        // glslang's note that it stopped after an error says nothing the error does not.
        const bool after_error = std::any_of(out.begin(), out.end(), [](const Diagnostic& e) { return e.error; });
        if (after_error && d.message == "'' : compilation terminated") continue;
        out.push_back(std::move(d));
    }
}

// Reads every live uniform and push-constant block from glslang's reflection of the linked
// program: the block list and sizes from TProgram::buildReflection, each member's offset and
// size from glslang's own layout rules (TIntermediate, the same code that writes the SPIR-V
// Offset decorations), and where each member is declared from the block type.
std::vector<Block> reflect_blocks(const glslang::TProgram& program) {
    std::vector<Block> blocks;
    for (int i = 0; i < program.getNumUniformBlocks(); ++i) {
        const glslang::TObjectReflection& r = program.getUniformBlock(i);
        const glslang::TType* type = r.getType();
        if (!type || !type->isStruct()) continue;
        const glslang::TQualifier& q = type->getQualifier();
        Block b;
        b.name = r.name;
        b.kind = q.isPushConstant() ? BlockKind::PushConstant : BlockKind::Uniform;
        b.set = q.hasSet() ? static_cast<int>(q.layoutSet) : -1;
        b.binding = q.hasBinding() ? static_cast<int>(q.layoutBinding) : -1;
        b.size = static_cast<uint32_t>(r.size);
        const glslang::TTypeList& fields = *type->getStruct();
        for (std::size_t m = 0; m < fields.size(); ++m) {
            const glslang::TType& field = *fields[m].type;
            const glslang::TQualifier& fq = field.getQualifier();
            const bool row_major = fq.layoutMatrix != glslang::ElmNone ? fq.layoutMatrix == glslang::ElmRowMajor
                                                                       : q.layoutMatrix == glslang::ElmRowMajor;
            int size = 0, stride = 0;
            glslang::TIntermediate::getMemberAlignment(field, size, stride, q.layoutPacking, row_major);
            BlockMember member;
            member.name = field.getFieldName().c_str();
            member.offset = static_cast<uint32_t>(glslang::TIntermediate::getOffset(*type, static_cast<int>(m)));
            member.size = static_cast<uint32_t>(size);
            member.file = fields[m].loc.getFilenameStr();
            member.line = fields[m].loc.line;
            b.members.push_back(std::move(member));
        }
        blocks.push_back(std::move(b));
    }
    return blocks;
}

// A failed step always leaves at least one error, even when glslang's log said nothing useful.
void ensure_error(std::vector<Diagnostic>& out, const std::string& top, const char* what) {
    for (const Diagnostic& d : out)
        if (d.error) return;
    out.push_back({top, 0, what, true});
}

}  // namespace

std::optional<Stage> stage_from_name(std::string_view name) {
    for (const StageEntry& e : kStages)
        if (e.name == name) return e.stage;
    return std::nullopt;
}

std::optional<Stage> stage_from_extension(const std::filesystem::path& file) {
    const std::string ext = file.extension().string();
    if (ext.size() < 2) return std::nullopt;
    return stage_from_name(std::string_view(ext).substr(1));
}

std::string_view stage_name(Stage stage) { return entry(stage).name; }

std::vector<Define> parse_defines(std::string_view list) {
    std::vector<Define> out;
    while (!list.empty()) {
        const auto comma = list.find(',');
        const std::string_view item = list.substr(0, comma);
        list = comma == std::string_view::npos ? std::string_view() : list.substr(comma + 1);
        if (item.empty()) continue;
        const auto eq = item.find('=');
        if (eq == std::string_view::npos)
            out.push_back({std::string(item), "1"});
        else
            out.push_back({std::string(item.substr(0, eq)), std::string(item.substr(eq + 1))});
    }
    return out;
}

std::string format(const Diagnostic& d) {
    std::string s = d.file;
    if (d.line > 0) s.append(":").append(std::to_string(d.line));
    s.append(": ");
    if (!d.error) s.append("warning: ");
    return s.append(d.message);
}

CompileResult compile(const std::filesystem::path& source, Stage stage, std::span<const Define> defines) {
    static const GlslangProcess process;
    CompileResult result;
    const std::string name = source.string();
    std::string text, error;
    if (!read_file(source, text, error)) {
        result.diagnostics.push_back({name, 0, "cannot read: " + error, true});
        return result;
    }

    const EShLanguage language = entry(stage).language;
    std::string preamble;
    for (const Define& d : defines) preamble += "#define " + d.name + " " + d.value + "\n";
    const auto messages = static_cast<EShMessages>(EShMsgSpvRules | EShMsgVulkanRules);

    // Declared before the program: glslang requires the program to be destroyed first.
    glslang::TShader shader(language);
    const char* strings[] = {text.c_str()};
    const int lengths[] = {static_cast<int>(text.size())};
    const char* names[] = {name.c_str()};
    shader.setStringsWithLengthsAndNames(strings, lengths, names, 1);
    shader.setPreamble(preamble.c_str());
    shader.setEnvInput(glslang::EShSourceGlsl, language, glslang::EShClientVulkan, 100);
    shader.setEnvClient(glslang::EShClientVulkan, glslang::EShTargetVulkan_1_3);
    shader.setEnvTarget(glslang::EShTargetSpv, glslang::EShTargetSpv_1_6);
    FileIncluder includer;
    const bool parsed = shader.parse(GetDefaultResources(), 100, false, messages, includer);
    parse_info_log(shader.getInfoLog(), name, result.diagnostics);
    if (!parsed) {
        ensure_error(result.diagnostics, name, "glslang failed to compile the shader");
        return result;
    }

    glslang::TProgram program;
    program.addShader(&shader);
    const bool linked = program.link(messages);
    parse_info_log(program.getInfoLog(), name, result.diagnostics);
    if (!linked) {
        ensure_error(result.diagnostics, name, "glslang failed to link the shader");
        return result;
    }
    if (program.buildReflection(EShReflectionAllBlockVariables | EShReflectionSeparateBuffers))
        result.blocks = reflect_blocks(program);
    else
        result.diagnostics.push_back({name, 0, "glslang could not reflect the linked shader", false});

    std::vector<unsigned int> words;
    spv::SpvBuildLogger logger;
    glslang::SpvOptions options;
    options.disableOptimizer = true;  // as glslangValidator without -O: the build embeds that
    options.validate = false;         // validation is spirv_check's job, with its own messages
    glslang::GlslangToSpv(*program.getIntermediate(language), words, &logger, &options);
    std::istringstream spv_log(logger.getAllMessages());
    for (std::string line; std::getline(spv_log, line);)
        if (!trim(line).empty()) result.diagnostics.push_back({name, 0, trim(line), false});
    static_assert(sizeof(unsigned int) == sizeof(uint32_t));
    result.spirv.assign(words.begin(), words.end());
    return result;
}

}  // namespace lambert::shaderc
