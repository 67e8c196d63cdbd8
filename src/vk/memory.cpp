#include "vk/memory.hpp"

#include <cstdint>
#include <string>

#include <sys/mman.h>
#include <unistd.h>

#include "vk/check.hpp"
#include "vk/context.hpp"

namespace lambert::vk {
namespace {

// The first memory type allowed by `bits` that has all of `required`, preferring one that also
// has all of `preferred`.
uint32_t find_memory_type(const Context& ctx, uint32_t bits, VkMemoryPropertyFlags required,
                          VkMemoryPropertyFlags preferred) {
    const VkPhysicalDeviceMemoryProperties& mp = ctx.memory_properties();
    for (VkMemoryPropertyFlags want : {required | preferred, required})
        for (uint32_t i = 0; i < mp.memoryTypeCount; ++i)
            if ((bits & (1u << i)) && (mp.memoryTypes[i].propertyFlags & want) == want) return i;
    throw VulkanError(VK_ERROR_OUT_OF_DEVICE_MEMORY,
                      "no Vulkan memory type with properties " + std::to_string(required));
}

VkDeviceMemory allocate(const Context& ctx, const VkMemoryRequirements& req, uint32_t type) {
    VkMemoryAllocateInfo info{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
    info.allocationSize = req.size;
    info.memoryTypeIndex = type;
    VkDeviceMemory memory = VK_NULL_HANDLE;
    VK_CHECK(vkAllocateMemory(ctx.device(), &info, nullptr, &memory));
    return memory;
}

}  // namespace

void populate_host_pages(HostRange range) {
#ifdef MADV_POPULATE_WRITE
    if (!range.data || range.size == 0) return;
    const auto page = static_cast<uintptr_t>(::sysconf(_SC_PAGESIZE));
    const auto start = (reinterpret_cast<uintptr_t>(range.data) + page - 1) & ~(page - 1);
    const auto end = (reinterpret_cast<uintptr_t>(range.data) + range.size) & ~(page - 1);
    if (end <= start) return;
    void* first = reinterpret_cast<void*>(start);
    ::madvise(first, end - start, MADV_HUGEPAGE);  // a hint: ignored where THP is off
    ::madvise(first, end - start, MADV_POPULATE_WRITE);  // EINVAL on older kernels: the pages come at first touch
#else
    (void)range;
#endif
}

PagePopulation::PagePopulation(std::vector<HostRange> ranges)
    : thread_([r = std::move(ranges)] {
          for (const HostRange& range : r) populate_host_pages(range);
      }) {}

Buffer::Buffer(const Context& ctx, VkDeviceSize size, VkBufferUsageFlags usage, HostAccess access)
    : device_(ctx.device()), size_(size) {
    VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
    info.size = size;
    info.usage = usage;
    info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
    VK_CHECK(vkCreateBuffer(device_, &info, nullptr, &buffer_));
    try {
        VkMemoryRequirements req;
        vkGetBufferMemoryRequirements(device_, buffer_, &req);
        const VkMemoryPropertyFlags required = VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT |
                                               (access == HostAccess::Write ? VK_MEMORY_PROPERTY_HOST_COHERENT_BIT : 0);
        const VkMemoryPropertyFlags preferred =
            access == HostAccess::Write ? VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT : VK_MEMORY_PROPERTY_HOST_CACHED_BIT;
        const uint32_t type = find_memory_type(ctx, req.memoryTypeBits, required, preferred);
        const VkMemoryPropertyFlags flags = ctx.memory_properties().memoryTypes[type].propertyFlags;
        coherent_ = (flags & VK_MEMORY_PROPERTY_HOST_COHERENT_BIT) != 0;
        cached_ = (flags & VK_MEMORY_PROPERTY_HOST_CACHED_BIT) != 0;
        memory_ = allocate(ctx, req, type);
        VK_CHECK(vkBindBufferMemory(device_, buffer_, memory_, 0));
        VK_CHECK(vkMapMemory(device_, memory_, 0, VK_WHOLE_SIZE, 0, &mapped_));
    } catch (...) {
        reset();
        throw;
    }
}

void Buffer::invalidate() const {
    if (coherent_ || !memory_) return;
    VkMappedMemoryRange range{VK_STRUCTURE_TYPE_MAPPED_MEMORY_RANGE};
    range.memory = memory_;
    range.size = VK_WHOLE_SIZE;
    VK_CHECK(vkInvalidateMappedMemoryRanges(device_, 1, &range));
}

void Buffer::flush() const {
    if (coherent_ || !memory_) return;
    VkMappedMemoryRange range{VK_STRUCTURE_TYPE_MAPPED_MEMORY_RANGE};
    range.memory = memory_;
    range.size = VK_WHOLE_SIZE;
    VK_CHECK(vkFlushMappedMemoryRanges(device_, 1, &range));
}

void Buffer::reset() {
    if (buffer_) vkDestroyBuffer(device_, buffer_, nullptr);
    if (memory_) vkFreeMemory(device_, memory_, nullptr);  // unmaps implicitly
    buffer_ = VK_NULL_HANDLE;
    memory_ = VK_NULL_HANDLE;
    mapped_ = nullptr;
    size_ = 0;
}

void Buffer::swap(Buffer& o) noexcept {
    std::swap(device_, o.device_);
    std::swap(buffer_, o.buffer_);
    std::swap(memory_, o.memory_);
    std::swap(size_, o.size_);
    std::swap(mapped_, o.mapped_);
    std::swap(coherent_, o.coherent_);
    std::swap(cached_, o.cached_);
}

Image::Image(const Context& ctx, const ImageDesc& desc) : device_(ctx.device()), desc_(desc) {
    VkImageCreateInfo info{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
    info.imageType = VK_IMAGE_TYPE_2D;
    info.format = desc.format;
    info.extent = {desc.extent.width, desc.extent.height, 1};
    info.mipLevels = desc.mip_levels;
    info.arrayLayers = 1;
    info.samples = desc.samples;
    info.tiling = VK_IMAGE_TILING_OPTIMAL;
    info.usage = desc.usage;
    info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
    info.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
    VK_CHECK(vkCreateImage(device_, &info, nullptr, &image_));
    try {
        VkMemoryRequirements req;
        vkGetImageMemoryRequirements(device_, image_, &req);
        const uint32_t type = find_memory_type(ctx, req.memoryTypeBits, 0, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
        memory_ = allocate(ctx, req, type);
        memory_size_ = req.size;
        VK_CHECK(vkBindImageMemory(device_, image_, memory_, 0));
        if (ctx.memory_properties().memoryTypes[type].propertyFlags & VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT)
            VK_CHECK(vkMapMemory(device_, memory_, 0, VK_WHOLE_SIZE, 0, &mapped_));

        VkImageViewCreateInfo vi{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
        vi.image = image_;
        vi.viewType = VK_IMAGE_VIEW_TYPE_2D;
        vi.format = desc.format;
        vi.subresourceRange = {desc.aspect, 0, desc.mip_levels, 0, 1};
        VK_CHECK(vkCreateImageView(device_, &vi, nullptr, &view_));
    } catch (...) {
        reset();
        throw;
    }
}

void Image::reset() {
    if (view_) vkDestroyImageView(device_, view_, nullptr);
    if (image_) vkDestroyImage(device_, image_, nullptr);
    if (memory_) vkFreeMemory(device_, memory_, nullptr);  // unmaps implicitly
    view_ = VK_NULL_HANDLE;
    image_ = VK_NULL_HANDLE;
    memory_ = VK_NULL_HANDLE;
    memory_size_ = 0;
    mapped_ = nullptr;
}

void Image::swap(Image& o) noexcept {
    std::swap(device_, o.device_);
    std::swap(image_, o.image_);
    std::swap(view_, o.view_);
    std::swap(memory_, o.memory_);
    std::swap(memory_size_, o.memory_size_);
    std::swap(mapped_, o.mapped_);
    std::swap(desc_, o.desc_);
}

}  // namespace lambert::vk
