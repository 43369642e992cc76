// A std::vector whose storage starts on a 64-byte boundary (a cache line), so that
// data laid out in 64-byte groups never straddles two lines.
#pragma once

#include <cstddef>
#include <new>
#include <vector>

template <class T>
struct CacheAlignedAllocator
{
    using value_type = T;
    static constexpr std::size_t kAlignment = 64;

    CacheAlignedAllocator() = default;
    template <class U>
    CacheAlignedAllocator(const CacheAlignedAllocator<U> &) noexcept
    {
    }

    T *allocate(std::size_t n)
    {
        return static_cast<T *>(::operator new(n * sizeof(T), std::align_val_t(kAlignment)));
    }
    void deallocate(T *p, std::size_t) noexcept { ::operator delete(p, std::align_val_t(kAlignment)); }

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
