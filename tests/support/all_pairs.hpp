#pragma once
// Brute-force broad phase: every pair, O(N²); the oracle for CellGrid in tests.
#include <cstdint>
#include <span>

#include "gouge/core/periodic_box.hpp"

namespace gouge {

/// Calls f(i, j, d) for every pair i < j whose bounding circles (minimum image)
/// are closer than alert, as CellGrid::for_each_pair does.
template <class F>
void for_each_pair_brute_force(std::span<const Vec2> x, std::span<const double> radius, const PeriodicBox& box,
                               double alert, F&& f) {
    for (std::uint32_t i = 0; i < x.size(); ++i)
        for (std::uint32_t j = i + 1; j < x.size(); ++j) {
            const Vec2 d = box.minimum_image(x[i] - x[j]);
            const double reach = radius[i] + radius[j] + alert;
            if (d.squaredNorm() < reach * reach) f(i, j, d);
        }
}

}  // namespace gouge
