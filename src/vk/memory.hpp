// Move-only owners of buffers and images with their memory. One allocation per resource: lambert
// makes a handful of long-lived resources per scene, so a sub-allocator would buy nothing yet.
#pragma once

#include <cstddef>
#include <thread>
#include <utility>
#include <vector>

#include <vulkan/vulkan.h>

namespace lambert::vk {

class Context;

// A range of host memory: mapped Vulkan memory, on a device whose memory is host memory
// (lavapipe) or in a host-visible type.
struct HostRange {
    void* data = nullptr;
    std::size_t size = 0;
};

// Backs the whole pages inside `range` with physical memory now instead of at their first
// touch: transparent huge pages where the kernel allows them (madvise MADV_HUGEPAGE), then
// MADV_POPULATE_WRITE. The contents stay as they are. On lavapipe, device memory is host memory
// and a first frame otherwise takes a page fault for every 4 KiB of its images (docs/performance.md#first-frame).
// Does nothing for an empty range or where the kernel lacks MADV_POPULATE_WRITE (Linux < 5.14).
void populate_host_pages(HostRange range);

// populate_host_pages of several ranges on a thread of its own, started on construction; wait()
// or destruction joins it. The ranges must stay mapped until then.
class PagePopulation {
public:
    PagePopulation() = default;
    explicit PagePopulation(std::vector<HostRange> ranges);
    ~PagePopulation() { wait(); }
    PagePopulation(PagePopulation&& o) noexcept = default;
    PagePopulation& operator=(PagePopulation&& o) noexcept {
        if (this != &o) {
            wait();
            thread_ = std::move(o.thread_);
        }
        return *this;
    }
    PagePopulation(const PagePopulation&) = delete;
    PagePopulation& operator=(const PagePopulation&) = delete;
    void wait() {
        if (thread_.joinable()) thread_.join();
    }

private:
    std::thread thread_;
};

enum class HostAccess {
    Write,  // host writes, device reads (vertex/index/uniform data): host-visible, coherent,
            // device-local when the device offers such memory (lavapipe: all of it)
    Read    // device writes, host reads (readback): host-visible, cached when available
};

class Buffer {
public:
    Buffer() = default;
    Buffer(const Context& ctx, VkDeviceSize size, VkBufferUsageFlags usage, HostAccess access);
    ~Buffer() { reset(); }
    Buffer(Buffer&& o) noexcept { swap(o); }
    Buffer& operator=(Buffer&& o) noexcept { if (this != &o) { reset(); swap(o); } return *this; }
    Buffer(const Buffer&) = delete;
    Buffer& operator=(const Buffer&) = delete;

    VkBuffer handle() const { return buffer_; }
    VkDeviceSize size() const { return size_; }
    void* mapped() const { return mapped_; }  // persistently mapped
    HostRange host_range() const { return {mapped_, static_cast<std::size_t>(size_)}; }
    // Host-cached memory: reading mapped() is as fast as reading any memory (lavapipe's is; a
    // GPU's device-local mapping is usually write-combined, fast to write and slow to read).
    bool host_cached() const { return cached_; }
    // Make device writes visible to the host before reading mapped() (no-op on coherent memory).
    void invalidate() const;
    // Make host writes visible to the device (no-op on coherent memory).
    void flush() const;

private:
    void reset();
    void swap(Buffer& o) noexcept;

    VkDevice device_ = VK_NULL_HANDLE;
    VkBuffer buffer_ = VK_NULL_HANDLE;
    VkDeviceMemory memory_ = VK_NULL_HANDLE;
    VkDeviceSize size_ = 0;
    void* mapped_ = nullptr;
    bool coherent_ = true;
    bool cached_ = false;
};

struct ImageDesc {
    VkFormat format = VK_FORMAT_UNDEFINED;
    VkExtent2D extent{};
    VkImageUsageFlags usage = 0;
    VkImageAspectFlags aspect = VK_IMAGE_ASPECT_COLOR_BIT;
    VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT;
    uint32_t mip_levels = 1;  // the view covers them all
};

// A 2D device-local image with one mip level, one layer, and a view of it.
class Image {
public:
    Image() = default;
    Image(const Context& ctx, const ImageDesc& desc);
    ~Image() { reset(); }
    Image(Image&& o) noexcept { swap(o); }
    Image& operator=(Image&& o) noexcept { if (this != &o) { reset(); swap(o); } return *this; }
    Image(const Image&) = delete;
    Image& operator=(const Image&) = delete;

    VkImage handle() const { return image_; }
    VkImageView view() const { return view_; }
    const ImageDesc& desc() const { return desc_; }
    // The image's memory as the host sees it, when its memory type is host-visible (mapped for
    // the image's lifetime; every type of lavapipe's is); empty otherwise. For populate_host_pages
    // only: the layout of the texels in it is the driver's.
    HostRange host_range() const { return {mapped_, mapped_ ? static_cast<std::size_t>(memory_size_) : 0}; }

private:
    void reset();
    void swap(Image& o) noexcept;

    VkDevice device_ = VK_NULL_HANDLE;
    VkImage image_ = VK_NULL_HANDLE;
    VkImageView view_ = VK_NULL_HANDLE;
    VkDeviceMemory memory_ = VK_NULL_HANDLE;
    VkDeviceSize memory_size_ = 0;
    void* mapped_ = nullptr;
    ImageDesc desc_{};
};

}  // namespace lambert::vk
