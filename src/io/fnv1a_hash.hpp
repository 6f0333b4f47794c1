#pragma once

#include <cstddef>
#include <cstdint>
#include <string_view>

namespace tribosph::io {

/// 64-bit FNV-1a hash of a byte stream (Fowler–Noll–Vo): h = (h xor byte) · 1099511628211 from
/// h = 14695981039346656037. Detects any single damaged byte; not a cryptographic hash.
class Fnv1aHash {
  public:
    void add(const void* data, std::size_t bytes) {
        const auto* p = static_cast<const unsigned char*>(data);
        std::uint64_t h = hash_;
        for (std::size_t i = 0; i < bytes; ++i) h = (h ^ p[i]) * 1099511628211ull;
        hash_ = h;
    }
    void add(std::string_view text) { add(text.data(), text.size()); }
    std::uint64_t value() const { return hash_; }

  private:
    std::uint64_t hash_ = 14695981039346656037ull;
};

}  // namespace tribosph::io
