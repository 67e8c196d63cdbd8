// Untrusted models may not make lambert read outside the folder of the file that names a
// resource, nor leak what they read through messages (docs/reliability.md, "Trust model").
// Every reproducing file is generated here; the "secret" is a file of random bytes outside the
// model's folder, and no rendering of its bytes may reach stdout, stderr or an image.
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include <fcntl.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include "image/png_io.hpp"
#include "io/open_beneath.hpp"
#include "scene/input_error.hpp"
#include "scene/input_files.hpp"
#include "support/process.hpp"

namespace lambert {
namespace {

namespace fs = std::filesystem;
using test::ProcessResult;
using test::run_process;

void write_file(const fs::path& p, const std::string& bytes) {
    fs::create_directories(p.parent_path());
    std::ofstream(p, std::ios::binary) << bytes;
}

// A glTF whose one triangle takes its indices (and positions) from buffer `uri`, of byteLength
// `length`: an out-of-range index error would print the buffer's words if messages quoted them.
std::string leaking_gltf(const std::string& uri, std::size_t length) {
    return R"({"asset":{"version":"2.0"},"buffers":[{"uri":")" + uri + R"(","byteLength":)" + std::to_string(length) +
           R"(}],"bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":48}],
"accessors":[{"bufferView":0,"componentType":5125,"count":3,"type":"SCALAR"},
{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3"}],
"meshes":[{"primitives":[{"attributes":{"POSITION":1},"indices":0}]}],"nodes":[{"mesh":0}],"scenes":[{"nodes":[0]}]})";
}

class Confinement : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() / ("lambert-confinement-" + std::to_string(::getpid()));
        fs::remove_all(dir_);
        fs::create_directories(dir_ / "model");
        std::mt19937 rng(12345);
        // 64 bytes whose 32-bit words are large (top byte 0x80..0xFF): as indices, all out of range.
        for (int i = 0; i < 16; ++i) {
            const uint32_t w = static_cast<uint32_t>(rng()) | 0x80000000u;
            words_.push_back(w);
            secret_.append(reinterpret_cast<const char*>(&w), 4);
        }
        write_file(dir_ / "secret.bin", secret_);
    }
    void TearDown() override { fs::remove_all(dir_); }

    // Nothing of the secret in the output: no word as a decimal or hex number, not its size.
    void expect_no_leak(const ProcessResult& r) const {
        for (const uint32_t w : words_) {
            EXPECT_EQ(r.output.find(std::to_string(w)), std::string::npos) << "a secret word leaked: " << r.output;
            char hex[16];
            std::snprintf(hex, sizeof hex, "%x", w);
            EXPECT_EQ(r.output.find(hex), std::string::npos) << r.output;
        }
        EXPECT_EQ(r.output.find("but got"), std::string::npos) << "the secret's size leaked: " << r.output;
        EXPECT_EQ(r.output.find(secret_.substr(0, 8)), std::string::npos) << "raw secret bytes in the output";
    }
    ProcessResult render(const fs::path& scene, std::vector<std::string> extra = {}) const {
        std::vector<std::string> args{"render", scene.string(), "--size", "32x32", "-o", out().string()};
        args.insert(args.end(), extra.begin(), extra.end());
        return run_process(args);
    }
    fs::path out() const { return dir_ / "out.png"; }

    fs::path dir_;
    std::string secret_;
    std::vector<uint32_t> words_;
};

TEST_F(Confinement, BufferUrisOutsideTheModelFolderAreRefusedAndLeakNothing) {
    fs::create_symlink("../secret.bin", dir_ / "model" / "link.bin");
    fs::create_directories(dir_ / "model" / "sub");
    const std::vector<std::string> uris{"../secret.bin", (dir_ / "secret.bin").string(), "link.bin",
                                        "sub/../../secret.bin", "..%2Fsecret.bin"};
    for (const std::string& uri : uris) {
        for (const std::size_t length : {std::size_t{64}, std::size_t{99999999}}) {
            write_file(dir_ / "model" / "leak.gltf", leaking_gltf(uri, length));
            const ProcessResult r = render(dir_ / "model" / "leak.gltf");
            EXPECT_EQ(r.exit_code, 3) << uri << ": " << r.output;
            EXPECT_NE(r.output.find("resolves outside the folder"), std::string::npos) << uri << ": " << r.output;
            expect_no_leak(r);
            EXPECT_FALSE(fs::exists(out()));
        }
    }
}

TEST_F(Confinement, BufferValuesNeverAppearInMessagesEvenWhenTheFileIsReachable) {
    // Positive control: with --allow-outside-files the secret is read (its words make every index
    // out of range), so the refusal above was the confinement and not a missing file.
    write_file(dir_ / "model" / "leak.gltf", leaking_gltf("../secret.bin", 64));
    const ProcessResult outside = render(dir_ / "model" / "leak.gltf", {"--allow-outside-files"});
    EXPECT_EQ(outside.exit_code, 3) << outside.output;
    EXPECT_NE(outside.output.find("out of range"), std::string::npos) << outside.output;
    expect_no_leak(outside);
    // The same bytes inside the folder: read, and still not quoted.
    write_file(dir_ / "model" / "inside.bin", secret_);
    write_file(dir_ / "model" / "inside.gltf", leaking_gltf("inside.bin", 64));
    const ProcessResult inside = render(dir_ / "model" / "inside.gltf");
    EXPECT_EQ(inside.exit_code, 3) << inside.output;
    EXPECT_NE(inside.output.find("out of range"), std::string::npos) << inside.output;
    expect_no_leak(inside);
}

TEST_F(Confinement, TheWorkingDirectoryIsNotSearched) {
    write_file(dir_ / "only-in-cwd.bin", secret_);
    write_file(dir_ / "model" / "cwd.gltf", leaking_gltf("only-in-cwd.bin", 64));
    test::ProcessOptions o;
    o.cwd = dir_;
    const ProcessResult r = run_process({"render", "model/cwd.gltf", "--size", "32x32", "-o", out().string()}, o);
    EXPECT_EQ(r.exit_code, 3) << r.output;
    EXPECT_NE(r.output.find("no such file"), std::string::npos) << r.output;
    expect_no_leak(r);
}

// A triangle covering the middle of the image, coloured by material `m` of `mtllib`.
std::string obj_with_mtl(const std::string& mtllib) {
    return "mtllib " + mtllib + "\nv -1 -1 0\nv 1 -1 0\nv 0 1 0\nvn 0 0 1\nusemtl m\nf 1//1 2//1 3//1\n";
}

TEST_F(Confinement, AnMtllibOutsideTheFolderIsRefusedAndItsColourNeverRendered) {
    write_file(dir_ / "outside.mtl", "newmtl m\nKd 1 0 0\n");
    write_file(dir_ / "model" / "a.obj", obj_with_mtl("../outside.mtl"));
    const ProcessResult r = render(dir_ / "model" / "a.obj");
    EXPECT_EQ(r.exit_code, 3) << r.output;
    EXPECT_NE(r.output.find("mtllib '../outside.mtl' resolves outside the folder"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(out()));
    // Positive control: allowed, the outside colour is what the centre shows (red, no green).
    const ProcessResult allowed = render(dir_ / "model" / "a.obj", {"--allow-outside-files"});
    ASSERT_EQ(allowed.exit_code, 0) << allowed.output;
    const RgbaImage img = read_png(out());
    const uint8_t* centre = &img.pixels[4 * (16 * img.width + 16)];
    EXPECT_GT(centre[0], 100) << "the outside material was not used";
    EXPECT_LT(centre[1], 60);
}

TEST_F(Confinement, SceneFileMeshesResolveBeneathTheSceneFolder) {
    write_file(dir_ / "model" / "a.obj", obj_with_mtl("none.mtl"));
    write_file(dir_ / "scenes" / "out.json", R"({"nodes": [{"mesh": {"file": "../model/a.obj"}}]})");
    const ProcessResult r = render(dir_ / "scenes" / "out.json");
    EXPECT_EQ(r.exit_code, 3) << r.output;
    EXPECT_NE(r.output.find("nodes[0].mesh.file '../model/a.obj' resolves outside the folder"), std::string::npos)
        << r.output;
    write_file(dir_ / "model" / "in.json", R"({"nodes": [{"mesh": {"file": "a.obj"}}]})");
    const ProcessResult inside = render(dir_ / "model" / "in.json");
    EXPECT_EQ(inside.exit_code, 0) << inside.output;
}

TEST_F(Confinement, MessagesQuoteAtMostAFewHundredBytesOfAnyInput) {
    const std::string junk(4 << 20, 'A');  // a 4 MB malformed data URI (no comma)
    write_file(dir_ / "model" / "big.gltf",
               R"({"asset":{"version":"2.0"},"buffers":[{"uri":"data:application/octet-stream;base64)" + junk +
                   R"(","byteLength":3}]})");
    const ProcessResult r = render(dir_ / "model" / "big.gltf");
    EXPECT_EQ(r.exit_code, 3) << r.output.substr(0, 2000);
    EXPECT_LT(r.output.size(), 2000u) << "the message echoes the input";
    // A scene file's unknown key of 1 MB, and a string of 1 MB where a number belongs.
    write_file(dir_ / "model" / "key.json", "{\"" + junk.substr(0, 1 << 20) + "\": 1, \"nodes\": []}");
    const ProcessResult key = render(dir_ / "model" / "key.json");
    EXPECT_EQ(key.exit_code, 3) << key.output.substr(0, 2000);
    EXPECT_LT(key.output.size(), 2000u) << "the message echoes the key";
    // An OBJ object name with a terminal escape and 1 MB of text, in an index error.
    write_file(dir_ / "model" / "name.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\no \x1b]0;owned\x07" + junk.substr(0, 1 << 20) + "\nf 1 2 9\n");
    const ProcessResult name = render(dir_ / "model" / "name.obj");
    EXPECT_EQ(name.exit_code, 3) << name.output.substr(0, 2000);
    EXPECT_LT(name.output.size(), 2000u) << "the message echoes the object name";
    EXPECT_EQ(name.output.find('\x1b'), std::string::npos) << "a terminal escape reached the output";
    write_file(dir_ / "model" / "unterminated.json", "{\"nodes\": [\"" + junk.substr(0, 1 << 20));
    const ProcessResult syntax = render(dir_ / "model" / "unterminated.json");
    EXPECT_EQ(syntax.exit_code, 3) << syntax.output.substr(0, 2000);
    EXPECT_LT(syntax.output.size(), 2000u) << "the parser's message echoes the input";
}

// ---- the primitive, both ways: openat2 RESOLVE_BENEATH and the check on the descriptor ----

class OpenBeneath : public ::testing::TestWithParam<BeneathMethod> {
protected:
    void SetUp() override {
        if (GetParam() == BeneathMethod::openat2 && !have_openat2()) GTEST_SKIP() << "the kernel has no openat2";
        dir_ = fs::temp_directory_path() / ("lambert-beneath-" + std::to_string(::getpid()));
        fs::remove_all(dir_);
        write_file(dir_ / "root" / "sub" / "a.txt", "a");
        write_file(dir_ / "x.txt", "x");
        fs::create_symlink("sub/a.txt", dir_ / "root" / "link-in");
        fs::create_symlink("../x.txt", dir_ / "root" / "link-out");
        fs::create_symlink("/etc/passwd", dir_ / "root" / "link-abs");
        root_ = ::open((dir_ / "root").c_str(), O_PATH | O_DIRECTORY | O_CLOEXEC);
    }
    void TearDown() override {
        if (root_ >= 0) ::close(root_);
        fs::remove_all(dir_);
    }
    // 0 when the name opens, else the errno.
    int open_error(const std::string& name) const {
        const UniqueFd fd = open_beneath(root_, name, O_RDONLY, GetParam());
        return fd ? 0 : errno;
    }
    fs::path dir_;
    int root_ = -1;
};

TEST_P(OpenBeneath, NamesThatStayBeneathOpen) {
    for (const char* name : {"sub/a.txt", "./sub/a.txt", "sub/../sub/a.txt", "link-in", "sub/./a.txt"})
        EXPECT_EQ(open_error(name), 0) << name;
}

TEST_P(OpenBeneath, NamesThatLeaveAreRefusedWithExdev) {
    for (const std::string& name : {std::string("../x.txt"), std::string("sub/../../x.txt"), std::string("link-out"),
                                    std::string("link-abs"), std::string("/etc/passwd"), (dir_ / "x.txt").string()})
        EXPECT_EQ(open_error(name), EXDEV) << name;
    EXPECT_EQ(open_error("missing.txt"), ENOENT);
}

INSTANTIATE_TEST_SUITE_P(Methods, OpenBeneath, ::testing::Values(BeneathMethod::openat2, BeneathMethod::fd_check),
                         [](const auto& p) { return p.param == BeneathMethod::openat2 ? "openat2" : "fd_check"; });

TEST(InputFiles, AFileUnderTwoNamesIsReadAndCountedOnceAndTheBudgetHolds) {
    const fs::path dir = fs::temp_directory_path() / ("lambert-inputfiles-" + std::to_string(::getpid()));
    fs::remove_all(dir);
    write_file(dir / "top.txt", "top");
    write_file(dir / "data.bin", std::string(1000, 'd'));
    fs::create_hard_link(dir / "data.bin", dir / "again.bin");
    InputLimits limits;
    limits.max_bytes = 1500;
    InputFiles files(limits);
    const InputFile& top = files.open(dir / "top.txt", 100);
    const InputFile& a = files.open_reference(top, "data.bin", "ref", 5000);
    const InputFile& b = files.open_reference(top, "./again.bin", "ref", 5000);
    EXPECT_EQ(a.bytes.get(), b.bytes.get()) << "the same inode must be read once";
    EXPECT_EQ(files.bytes_read(), 1003u);
    write_file(dir / "more.bin", std::string(600, 'm'));
    try {
        files.open_reference(top, "more.bin", "ref", 5000);
        FAIL() << "over the budget";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("budget of 1500 bytes"), std::string::npos) << e.what();
    }
    ASSERT_EQ(::mkfifo((dir / "fifo").c_str(), 0600), 0);  // must not block the open
    EXPECT_THROW(files.open_reference(top, "fifo", "ref", 5000), InputError);
    EXPECT_EQ(files.open_reference_if_present(top, "absent.mtl", "ref", 5000), nullptr);
    fs::remove_all(dir);
}

}  // namespace
}  // namespace lambert
