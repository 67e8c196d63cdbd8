// Large buffers on transparent huge pages. Writing a fresh 4 KiB page costs a page fault, and on
// the virtual machines lambert is measured on a fault costs 10 to 45 us: first-touching 400 MB
// took 4.6 s there, against 0.15 s on 2 MiB pages (docs/performance.md#preparation). So
// buffers of many megabytes that are about to be written for the first time (mesh streams,
// vertex-order tables, mapped upload buffers) ask for huge pages first. Only a hint: with THP off
// (or "never"), on memory that cannot have them (a GPU's mapping) or already touched, nothing
// changes.
#pragma once

#include <cstddef>
#include <vector>

namespace lambert {

// Below this a buffer is left alone (it spans at most one huge page).
inline constexpr std::size_t kHugePageAdviceBytes = std::size_t(4) << 20;

// madvise(MADV_HUGEPAGE) on the 2 MiB-aligned interior of [data, data + bytes), when bytes is at
// least kHugePageAdviceBytes. Errors are ignored.
void advise_huge_pages(void* data, std::size_t bytes);

// reserve(n) on an empty vector, then the advice on its new storage (before anything is written).
template <typename T>
void reserve_huge(std::vector<T>& v, std::size_t n) {
    if (!v.empty() || n <= v.capacity()) {
        v.reserve(n);
        return;
    }
    v.reserve(n);
    advise_huge_pages(v.data(), n * sizeof(T));
}

// resize(n) of an empty vector, with its storage advised before the values are written.
template <typename T>
void resize_huge(std::vector<T>& v, std::size_t n) {
    reserve_huge(v, n);
    v.resize(n);
}

}  // namespace lambert
