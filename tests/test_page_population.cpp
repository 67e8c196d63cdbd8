// Pages populated before the first frame (vk::populate_host_pages, vk::PagePopulation): an
// anonymous mapping is resident afterwards (mincore) with its contents unchanged; the colour and
// depth images and readback buffers of a FrameImages are resident before any frame touched them
// (with the validation layer on). That the frames' pixels are unchanged is every image test's.
#include <cstdint>
#include <cstring>
#include <vector>

#include <sys/mman.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include "render/frame_images.hpp"
#include "support/gpu_fixture.hpp"
#include "vk/memory.hpp"

namespace lambert {
namespace {

// Resident pages of the whole pages inside [p, p + size).
std::size_t resident_pages(const void* p, std::size_t size) {
    const auto page = static_cast<uintptr_t>(::sysconf(_SC_PAGESIZE));
    const auto start = (reinterpret_cast<uintptr_t>(p) + page - 1) & ~(page - 1);
    const auto end = (reinterpret_cast<uintptr_t>(p) + size) & ~(page - 1);
    if (end <= start) return 0;
    std::vector<unsigned char> vec((end - start) / page);
    if (::mincore(reinterpret_cast<void*>(start), end - start, vec.data()) != 0) return 0;
    std::size_t n = 0;
    for (unsigned char v : vec) n += v & 1u;
    return n;
}

std::size_t whole_pages(const void* p, std::size_t size) {
    const auto page = static_cast<uintptr_t>(::sysconf(_SC_PAGESIZE));
    const auto start = (reinterpret_cast<uintptr_t>(p) + page - 1) & ~(page - 1);
    const auto end = (reinterpret_cast<uintptr_t>(p) + size) & ~(page - 1);
    return end > start ? (end - start) / page : 0;
}

TEST(PagePopulation, AnonymousMemoryBecomesResidentWithItsContents) {
    const std::size_t size = 8u << 20;
    void* p = ::mmap(nullptr, size, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    ASSERT_NE(p, MAP_FAILED);
    auto* bytes = static_cast<unsigned char*>(p);
    const std::size_t page = static_cast<std::size_t>(::sysconf(_SC_PAGESIZE));
    std::memset(bytes + 3 * page, 0x5a, page);  // one page touched before
    ASSERT_LE(resident_pages(p, size), 1u + 512u);  // at most that page (a huge page around it, where THP is always on)
    vk::populate_host_pages({p, size});
    EXPECT_EQ(resident_pages(p, size), whole_pages(p, size));
    for (std::size_t i = 0; i < page; ++i) ASSERT_EQ(bytes[3 * page + i], 0x5a) << i;
    EXPECT_EQ(bytes[0], 0);
    EXPECT_EQ(bytes[size - 1], 0);
    ::munmap(p, size);
}

TEST(PagePopulation, OnItsOwnThreadUntilWait) {
    const std::size_t size = 4u << 20;
    void* p = ::mmap(nullptr, size, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    ASSERT_NE(p, MAP_FAILED);
    {
        vk::PagePopulation population({{p, size}, {nullptr, 0}});
        population.wait();
        EXPECT_EQ(resident_pages(p, size), whole_pages(p, size));
    }
    ::munmap(p, size);
}

class FramePages : public test::GpuTest {};

// Before any frame: every image and buffer of a FrameImages made with its readback is resident
// once the population has finished (the first record_render waits for the same).
TEST_F(FramePages, ImagesAndReadbackAreResidentBeforeTheFirstFrame) {
    FrameImages images(context(), Extent{512, 256}, VK_SAMPLE_COUNT_1_BIT, ColorPrecision::Unorm8, /*read_depth=*/true,
                       /*readback_now=*/true);
    images.wait_populated();
    const std::vector<vk::HostRange> ranges = images.host_ranges();
    ASSERT_EQ(ranges.size(), 4u);  // colour, depth, their two readback buffers (lavapipe: all host-visible)
    for (const vk::HostRange& r : ranges) {
        ASSERT_NE(r.data, nullptr);
        EXPECT_GE(r.size, std::size_t(512) * 256 * 4);
        EXPECT_EQ(resident_pages(r.data, r.size), whole_pages(r.data, r.size));
    }
}

}  // namespace
}  // namespace lambert
