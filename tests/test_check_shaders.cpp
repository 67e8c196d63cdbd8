// `lambert check-shaders`: the real binary over lambert's shaders (one ok line per variant) and
// over deliberately broken shaders in tests/data/shaders/ (each fails at the right file and
// line, with exit code 7); plus the shaderc library's reflection of lit.vert.
#include <cstdio>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <lambert/shader_sources.hpp>
#include <sys/wait.h>

#include "shaderc/glsl_compiler.hpp"
#include "shaderc/layout_check.hpp"
#include "shaderc/spirv_check.hpp"

namespace lambert {
namespace {

constexpr int kExitShader = 7;  // src/app/exit_codes.hpp

struct Result {
    int exit_code;
    std::vector<std::string> lines;  // stdout and stderr
};

// Runs `lambert check-shaders ARGS` from the source folder, so paths print relative to it.
Result check_shaders(const std::string& args) {
    const std::string cmd = std::string("cd '") + LAMBERT_SOURCE_DIR + "' && '" + LAMBERT_BINARY +
                            "' check-shaders " + args + " 2>&1";
    Result r{-1, {}};
    FILE* p = popen(cmd.c_str(), "r");
    if (!p) return r;
    std::string out;
    char buf[4096];
    std::size_t n;
    while ((n = fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, n);
    const int status = pclose(p);
    r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    for (std::size_t b = 0, e; b < out.size(); b = e + 1) {
        e = out.find('\n', b);
        if (e == std::string::npos) e = out.size();
        r.lines.push_back(out.substr(b, e - b));
    }
    return r;
}

std::string dump(const Result& r) {
    std::string s = "exit " + std::to_string(r.exit_code) + "\n";
    for (const std::string& l : r.lines) s += l + "\n";
    return s;
}

bool starts_with(const std::string& s, const std::string& prefix) { return s.rfind(prefix, 0) == 0; }

// A broken shader: exit 7, the first line at `location` ("file:line: ") containing `text`, and
// the summary "0 ok, 1 failed" last.
void expect_failure(const std::string& args, const std::string& location, const std::string& text) {
    const Result r = check_shaders(args);
    EXPECT_EQ(r.exit_code, kExitShader) << dump(r);
    ASSERT_GE(r.lines.size(), 2u) << dump(r);
    EXPECT_TRUE(starts_with(r.lines.front(), location)) << "want " << location << "\n" << dump(r);
    EXPECT_NE(r.lines.front().find(text), std::string::npos) << "want " << text << "\n" << dump(r);
    EXPECT_EQ(r.lines.back(), "0 ok, 1 failed") << dump(r);
}

TEST(CheckShaders, LambertsShadersPassWithOneOkLinePerVariant) {
    const Result r = check_shaders("");
    EXPECT_EQ(r.exit_code, 0) << dump(r);
    int ok_lines = 0;
    for (const std::string& l : r.lines) ok_lines += l.size() > 4 && l.compare(l.size() - 4, 4, ": ok") == 0;
    for (const ShaderVariantSource& v : shader_variant_sources()) {
        const std::string want = "shaders/" + std::string(v.source) + " [" + std::string(v.name) + "]: ok";
        int seen = 0;
        for (const std::string& l : r.lines) seen += l == want;
        EXPECT_EQ(seen, 1) << want << "\n" << dump(r);
    }
    EXPECT_GE(ok_lines, static_cast<int>(shader_variant_sources().size()));
    EXPECT_EQ(r.lines.back(), std::to_string(ok_lines) + " ok, 0 failed") << dump(r);
}

TEST(CheckShaders, ExplicitSourceFileIsCheckedAsEachOfItsVariants) {
    const Result r = check_shaders("shaders/lit.frag");
    EXPECT_EQ(r.exit_code, 0) << dump(r);
    std::vector<std::string> want;  // every fragment module of the CMakeLists.txt table, in its order
    for (const ShaderVariantSource& v : shader_variant_sources())
        if (v.stage == "frag") want.push_back("shaders/lit.frag [" + std::string(v.name) + "]: ok");
    EXPECT_GE(want.size(), 9u);  // ambient and diffuse x position x materials, and Gouraud
    want.push_back(std::to_string(want.size()) + " ok, 0 failed");
    EXPECT_EQ(r.lines, want);
}

TEST(CheckShaders, SyntaxErrorNamesFileAndLine) {
    expect_failure("tests/data/shaders/syntax_error.frag", "tests/data/shaders/syntax_error.frag:6: ", "syntax error");
}

TEST(CheckShaders, TypeErrorNamesFileAndLine) {
    expect_failure("tests/data/shaders/type_error.frag", "tests/data/shaders/type_error.frag:6: ", "cannot convert");
}

TEST(CheckShaders, ErrorInAnIncludedFileNamesThatFile) {
    expect_failure("tests/data/shaders/include_error.frag", "tests/data/shaders/include_error.glsl:5: ",
                   "'undeclared_gain' : undeclared identifier [frag, from tests/data/shaders/include_error.frag]");
}

TEST(CheckShaders, MissingIncludeNamesThePathTried) {
    expect_failure("tests/data/shaders/missing_include.frag", "tests/data/shaders/missing_include.frag:5: ",
                   "cannot read tests/data/shaders/no_such_header.glsl");
}

TEST(CheckShaders, OversizePushConstantsFailAtTheMemberPastTheLimit) {
    expect_failure("tests/data/shaders/oversize_push.vert", "tests/data/shaders/oversize_push.vert:9: ",
                   "is 144 bytes, beyond the 128 bytes Vulkan guarantees");
}

TEST(CheckShaders, PushConstantOffsetDisagreeingWithCppFails) {
    expect_failure("--as full_vert tests/data/shaders/wrong_normal_offset.vert",
                   "tests/data/shaders/wrong_normal_offset.vert:13: ",
                   "'Draw.normal_matrix' is at offset 64, C++ DrawConstants::normal_matrix at 80 [full_vert]");
}

TEST(CheckShaders, FrameUniformsDisagreeingWithCppFail) {
    expect_failure("--as diffuse_frag tests/data/shaders/wrong_frame.frag", "tests/data/shaders/wrong_frame.frag:7: ",
                   "'Frame.viewer_axis' is at offset 64, C++ FrameUniforms::viewer_axis at 80");
}

TEST(CheckShaders, ForeignShaderAtThe128ByteLimitPasses) {
    const Result r = check_shaders("tests/data/shaders/foreign_ok.comp");
    EXPECT_EQ(r.exit_code, 0) << dump(r);
    EXPECT_EQ(r.lines, (std::vector<std::string>{"tests/data/shaders/foreign_ok.comp [comp]: ok", "1 ok, 0 failed"}));
}

TEST(CheckShaders, OneFailureFailsTheRunButEveryFileIsChecked) {
    const Result r = check_shaders("tests/data/shaders/foreign_ok.comp tests/data/shaders/syntax_error.frag");
    EXPECT_EQ(r.exit_code, kExitShader) << dump(r);
    EXPECT_EQ(r.lines.back(), "1 ok, 1 failed") << dump(r);
}

TEST(CheckShaders, AMissingFileIsAnInputErrorAndAnUnknownStageAShaderFailure) {
    const Result missing = check_shaders("tests/data/shaders/no_such_file.vert");
    EXPECT_EQ(missing.exit_code, 3) << dump(missing);  // nothing to compile: not a shader failure
    EXPECT_NE(dump(missing).find("tests/data/shaders/no_such_file.vert: no such file"), std::string::npos) << dump(missing);
    expect_failure("tests/data/shaders/include_error.glsl", "tests/data/shaders/include_error.glsl: ",
                   "cannot tell the shader stage");
}

TEST(CheckShaders, UnknownVariantIsAUsageError) {
    const Result r = check_shaders("--as no_such_variant shaders/lit.vert");
    EXPECT_EQ(r.exit_code, 2) << dump(r);
    EXPECT_NE(dump(r).find("full_vert"), std::string::npos) << dump(r);  // lists the known names
}

TEST(CheckShaders, ShaderDirOptionIsUsed) {
    const Result r = check_shaders("--shader-dir tests/data/shaders/no_such_folder");
    EXPECT_EQ(r.exit_code, 3) << dump(r);  // the folder is missing: an input error, nothing compiled
    EXPECT_NE(dump(r).find("no_such_folder: cannot list the shader folder"), std::string::npos) << dump(r);
}

// The library on its own: reflection of the full variant matches gpu_interface.hpp's numbers.
TEST(ShadercLibrary, ReflectsFullVariantPushConstants) {
    using namespace lambert::shaderc;
    const std::vector<Define> defines = parse_defines("LIGHTING=2");
    const CompileResult r = compile(std::string(LAMBERT_SOURCE_DIR) + "/shaders/lit.vert", Stage::Vertex, defines);
    ASSERT_TRUE(r.ok());
    EXPECT_TRUE(validate_spirv(r.spirv).empty());
    const Block* draw = nullptr;
    for (const Block& b : r.blocks)
        if (b.kind == BlockKind::PushConstant) draw = &b;
    ASSERT_NE(draw, nullptr);
    EXPECT_EQ(draw->size, 128u);
    ASSERT_EQ(draw->members.size(), 2u);
    EXPECT_EQ(draw->members[1].name, "normal_matrix");
    EXPECT_EQ(draw->members[1].offset, 80u);
    EXPECT_EQ(draw->members[1].size, 48u);  // std430 mat3: three vec4-aligned columns
    EXPECT_TRUE(check_layout(r.blocks, lambert_rules("full_vert"), "lit.vert").empty());
    // The same block is too big for the 80-byte range of the rigid pipeline.
    EXPECT_FALSE(check_layout(r.blocks, lambert_rules("rigid_vert"), "lit.vert").empty());
}

}  // namespace
}  // namespace lambert
