#pragma once
// FNV-1a 64-bit hash of bytes (Fowler, Noll & Vo): checkpoint checksums and
// trajectory hashes. Chain calls by passing the previous result as `h`.
#include <cstddef>
#include <cstdint>

namespace gouge {

/// FNV-1a 64-bit offset basis.
inline constexpr std::uint64_t fnv1a_basis = 1469598103934665603ull;

/// FNV-1a 64 of n bytes at data, continuing from h.
inline std::uint64_t fnv1a(const void* data, std::size_t n, std::uint64_t h = fnv1a_basis) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t k = 0; k < n; ++k) h = (h ^ p[k]) * 1099511628211ull;
    return h;
}

}  // namespace gouge
