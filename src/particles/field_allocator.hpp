#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <new>
#include <vector>

namespace tribosph::particles {

/// The allocator of the per-particle arrays: each array starts on a 64-byte boundary (a listed
/// cluster's 8 values are one cache line, never two) at a page offset of its own, k × 64 bytes
/// with k cycling through the 64 lines of a page. The pair loop reads up to 20 fields of one
/// cluster at the same index; arrays that all began at the same page offset (as large
/// allocations do, each its own mapping) put those lines in one set of the 8-way L1 cache, and
/// the 432k accelerations pass ran 1.6× slower. Addresses never enter a result.
template <class T>
struct FieldAllocator {
    using value_type = T;
    static constexpr std::size_t page = 4096, line = 64;

    FieldAllocator() = default;
    template <class U>
    FieldAllocator(const FieldAllocator<U>&) noexcept {}

    T* allocate(std::size_t n) {
        auto* raw =
            static_cast<std::byte*>(::operator new (n * sizeof(T) + page, std::align_val_t{page}));
        return reinterpret_cast<T*>(raw + next_offset());
    }
    void deallocate(T* p, std::size_t) noexcept {
        // the offset is below a page: the page boundary below p is the allocation
        const auto at = reinterpret_cast<std::uintptr_t>(p);
        ::operator delete (reinterpret_cast<void*>(at - at % page), std::align_val_t{page});
    }

    friend bool operator==(const FieldAllocator&, const FieldAllocator&) { return true; }

  private:
    static std::size_t next_offset() {
        static std::atomic<std::size_t> count{0};
        return (count.fetch_add(1, std::memory_order_relaxed) % (page / line)) * line;
    }
};

/// One per-particle array of doubles (ParticleState, ParticleTags, DerivedFields, Rates).
using Field = std::vector<double, FieldAllocator<double>>;

}  // namespace tribosph::particles
