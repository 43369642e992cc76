#include "core/CacheAligned.h"

#include "core/Platform.h"

namespace {

constexpr std::size_t kCacheLine = 64;
constexpr std::size_t kHugePage = std::size_t(2) << 20;

bool isLarge(std::size_t bytes) { return bytes >= kHugePage; }

} // namespace

void *allocateCacheAligned(std::size_t bytes)
{
    if (!isLarge(bytes))
        return ::operator new(bytes, std::align_val_t(kCacheLine));
    // Whole huge pages, so that the hint covers the block.
    const std::size_t rounded = (bytes + kHugePage - 1) / kHugePage * kHugePage;
    void *p = ::operator new(rounded, std::align_val_t(kHugePage));
    platform::adviseHugePages(p, rounded); // only a hint (Linux)
    return p;
}

void freeCacheAligned(void *p, std::size_t bytes) noexcept
{
    ::operator delete(p, std::align_val_t(isLarge(bytes) ? kHugePage : kCacheLine));
}
