#pragma once
// A hash of a system's state: equal hashes, equal trajectories (to the bit).
// A change detector for refactorings and a check of determinism (the same
// seed and build, any thread count); not a physics test.
#include <cstdint>

#include "gouge/core/hash.hpp"
#include "gouge/solver/system.hpp"

namespace gouge {

/// FNV-1a of every pose, body velocity, wall position and shift, and of a
/// Lees–Edwards cell's height, shift and displacement.
template <Shape S>
[[nodiscard]] std::uint64_t state_hash(const System<S>& sys) {
    std::uint64_t h = fnv1a_basis;
    for (const auto& p : sys.pose) {
        const double v[3] = {p.x.x(), p.x.y(), p.theta};
        h = fnv1a(v, sizeof v, h);
    }
    h = fnv1a(sys.motion.data(), sys.motion.size() * sizeof(BodyMotion), h);
    for (const auto& w : sys.wall) {
        const double v[2] = {w.y, w.shift};
        h = fnv1a(v, sizeof v, h);
    }
    if (sys.lees_edwards) {
        const double v[3] = {sys.lees_edwards->height, sys.lees_edwards->shift, sys.lees_edwards->displacement};
        h = fnv1a(v, sizeof v, h);
    }
    return h;
}

}  // namespace gouge
