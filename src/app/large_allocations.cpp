// The lambert program's global operator new and delete: every allocation of at least 1 MiB is
// aligned to 2 MiB, rounded up to whole 2 MiB, and advised onto transparent huge pages before
// anything is written to it. A mesh is prepared into a few large buffers that are written once;
// on the virtual machines lambert is measured on, each 4 KiB page touched for the first time
// costs a 10-45 us fault, which made page faults the largest part of preparing a mesh
// (docs/performance.md#preparation). Below 1 MiB, and where THP is off, this is plain malloc.
// Memory comes from aligned_alloc and malloc and goes back through free, so the sized,
// array and aligned forms all meet in the same two functions. Not built into sanitizer builds,
// whose runtimes replace these operators themselves.
#if !defined(__SANITIZE_ADDRESS__) && !defined(__SANITIZE_THREAD__)

#include <cstddef>
#include <cstdlib>
#include <new>

#include "io/huge_pages.hpp"

namespace {

constexpr std::size_t kLarge = std::size_t(1) << 20;
constexpr std::size_t kHugePage = std::size_t(2) << 20;

void* allocate(std::size_t bytes, std::size_t alignment) noexcept {
    if (bytes >= kLarge) {
        const std::size_t rounded = (bytes + kHugePage - 1) & ~(kHugePage - 1);
        if (rounded < bytes) return nullptr;  // overflow
        void* p = std::aligned_alloc(alignment > kHugePage ? alignment : kHugePage, rounded);
        if (p) lambert::advise_huge_pages(p, rounded);
        return p;
    }
    if (alignment <= alignof(std::max_align_t)) return std::malloc(bytes ? bytes : 1);
    const std::size_t rounded = (bytes + alignment - 1) & ~(alignment - 1);
    return std::aligned_alloc(alignment, rounded ? rounded : alignment);
}

void* allocate_or_throw(std::size_t bytes, std::size_t alignment) {
    for (;;) {
        if (void* p = allocate(bytes, alignment)) return p;
        const std::new_handler handler = std::get_new_handler();
        if (!handler) throw std::bad_alloc();
        handler();
    }
}

}  // namespace

void* operator new(std::size_t n) { return allocate_or_throw(n, alignof(std::max_align_t)); }
void* operator new[](std::size_t n) { return allocate_or_throw(n, alignof(std::max_align_t)); }
void* operator new(std::size_t n, std::align_val_t a) { return allocate_or_throw(n, std::size_t(a)); }
void* operator new[](std::size_t n, std::align_val_t a) { return allocate_or_throw(n, std::size_t(a)); }
void* operator new(std::size_t n, const std::nothrow_t&) noexcept { return allocate(n, alignof(std::max_align_t)); }
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept { return allocate(n, alignof(std::max_align_t)); }
void* operator new(std::size_t n, std::align_val_t a, const std::nothrow_t&) noexcept { return allocate(n, std::size_t(a)); }
void* operator new[](std::size_t n, std::align_val_t a, const std::nothrow_t&) noexcept { return allocate(n, std::size_t(a)); }

void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t, const std::nothrow_t&) noexcept { std::free(p); }

#endif
