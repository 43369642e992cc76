// A std::vector whose storage starts on a 64-byte boundary (a cache line), so that
// data laid out in 64-byte groups never straddles two lines.
//
// Large blocks are also offered to the operating system as huge pages where it takes
// such hints (Linux): a BVH is written once, all at once, and on virtual machines the
// first touch of each ordinary 4 KiB page can cost more than building what goes in it.
#pragma once

#include <cstddef>
#include <new>
#include <vector>

// Allocates bytes aligned to 64 (2 MiB for large blocks); frees what it allocated.
void *allocateCacheAligned(std::size_t bytes);
void freeCacheAligned(void *p, std::size_t bytes) noexcept;

template <class T>
struct CacheAlignedAllocator
{
    using value_type = T;

    CacheAlignedAllocator() = default;
    template <class U>
    CacheAlignedAllocator(const CacheAlignedAllocator<U> &) noexcept
    {}

    T *allocate(std::size_t n) { return static_cast<T *>(allocateCacheAligned(n * sizeof(T))); }
    void deallocate(T *p, std::size_t n) noexcept { freeCacheAligned(p, n * sizeof(T)); }

    template <class U>
    bool operator==(const CacheAlignedAllocator<U> &) const noexcept
    {
        return true;
    }
    template <class U>
    bool operator!=(const CacheAlignedAllocator<U> &) const noexcept
    {
        return false;
    }
};

template <class T>
using CacheAlignedVector = std::vector<T, CacheAlignedAllocator<T>>;
