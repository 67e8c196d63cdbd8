// Work split across two threads only for speed still gets done, with the same result, where the
// system refuses a thread (io/optional_thread.hpp): pthread_create is interposed here so that it
// fails with EAGAIN, as under a process or memory limit, while `g_refuse` is set. CPU only.
#include <gtest/gtest.h>

#include <dlfcn.h>
#include <pthread.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <random>
#include <sstream>

#include "io/optional_thread.hpp"
#include "render/mesh_layout.hpp"
#include "scene/procedural.hpp"
#include "support/import_util.hpp"

namespace {

std::atomic<bool> g_refuse{false};
std::atomic<int> g_refused{0};

}  // namespace

// Every std::thread of this program (libstdc++ calls pthread_create) comes through here.
extern "C" int pthread_create(pthread_t* thread, const pthread_attr_t* attr, void* (*start)(void*), void* arg) {
    if (g_refuse.load()) {
        ++g_refused;
        return EAGAIN;
    }
    using Create = int (*)(pthread_t*, const pthread_attr_t*, void* (*)(void*), void*);
    static const auto real = reinterpret_cast<Create>(dlsym(RTLD_NEXT, "pthread_create"));
    return real(thread, attr, start, arg);
}

namespace lambert {
namespace {

using namespace lambert::test;

struct Refusal {
    Refusal() {
        g_refused = 0;
        g_refuse = true;
    }
    ~Refusal() { g_refuse = false; }
};

TEST(OptionalThread, RunsTheWorkOnAThreadOrLeavesItToTheCaller) {
    std::atomic<int> runs{0};
    auto work = [&] { ++runs; };
    {
        std::jthread t = thread_if_possible(work);
        ASSERT_TRUE(t.joinable());
    }
    EXPECT_EQ(runs.load(), 1);
    {
        const Refusal refusal;
        std::jthread t = thread_if_possible(work);
        EXPECT_FALSE(t.joinable());
        EXPECT_EQ(g_refused.load(), 1);
    }
    EXPECT_EQ(runs.load(), 1);  // not run: the caller does it
}

// An OBJ large enough for the two-thread parse (256 KiB and more) and the two-thread builder
// (16k flat triangles and more) imports to the same meshes, byte for byte, with every thread
// refused.
TEST(OptionalThread, ObjImportWithoutThreadsIsTheSameMesh) {
    TempDir dir;
    std::mt19937 rng(11);
    std::ostringstream text;
    const int vertices = 4000, faces = 24000;
    for (int i = 0; i < vertices; ++i)
        text << "v " << int(rng() % 2001) - 1000 << '.' << rng() % 1000 << ' ' << int(rng() % 201) - 100 << ' '
             << int(rng() % 50) << '\n';
    for (int i = 0; i < faces; ++i)
        text << "f " << 1 + rng() % vertices << ' ' << 1 + rng() % vertices << ' ' << 1 + rng() % vertices << '\n';
    ASSERT_GT(text.str().size(), std::size_t(256) << 10);
    const fs::path p = dir.write("big.obj", text.str());
    const Scene threaded = load(p);
    Scene alone;
    {
        const Refusal refusal;
        alone = load(p);
        EXPECT_GE(g_refused.load(), 2) << "the parse and the builder each asked for a thread";
    }
    ASSERT_EQ(threaded.meshes.size(), 1u);
    ASSERT_EQ(alone.meshes.size(), 1u);
    const Mesh &a = threaded.meshes[0], &b = alone.meshes[0];
    ASSERT_GT(a.indices.size(), 3u * 23000);
    expect_same_mesh(a, b);
}

// A mesh large enough for the two-thread upload layout (render/mesh_layout.hpp) is laid out as
// the one-thread loop lays it out, with every thread refused.
TEST(OptionalThread, MeshLayoutWithoutThreadsIsTheSerialLayout) {
    const std::vector<Mesh> meshes = {make_sphere(400, 200), make_sphere(12, 6)};
    std::size_t v = 0, i = 0;
    for (const Mesh& m : meshes) {
        v += m.positions.size();
        i += m.indices.size();
    }
    ASSERT_GT(meshes[0].indices.size(), std::size_t(3) << 17);  // the two-thread threshold
    struct Out {
        std::vector<glm::vec3> positions, normals;
        std::vector<uint32_t> indices;
    };
    Out a{std::vector<glm::vec3>(v, glm::vec3(-7.0f)), std::vector<glm::vec3>(v, glm::vec3(-7.0f)),
          std::vector<uint32_t>(i, 0xDEADBEEFu)};
    Out b = a;
    std::vector<MeshRange> ra;
    {
        const Refusal refusal;
        ra = write_mesh_streams(meshes, {a.positions.data(), a.normals.data(), nullptr, nullptr, a.indices.data(), true});
        EXPECT_GE(g_refused.load(), 1);
    }
    const std::vector<MeshRange> rb =
        write_mesh_streams_serial(meshes, {b.positions.data(), b.normals.data(), nullptr, nullptr, b.indices.data(), true});
    ASSERT_EQ(ra.size(), rb.size());
    for (std::size_t k = 0; k < ra.size(); ++k) {
        EXPECT_EQ(ra[k].first_index, rb[k].first_index);
        EXPECT_EQ(ra[k].index_count, rb[k].index_count);
        EXPECT_EQ(ra[k].vertex_offset, rb[k].vertex_offset);
    }
    EXPECT_TRUE(a.indices == b.indices);
    EXPECT_TRUE(a.positions == b.positions);
    EXPECT_TRUE(a.normals == b.normals);
}

}  // namespace
}  // namespace lambert
