#pragma once
// A domain periodic in x with period `width` (docs/method.md, "The shear cell"); y is not periodic.
#include <cmath>
#include <limits>

#include "gouge/core/types.hpp"

namespace gouge {

/// Periodicity along x. A width of +infinity means "not periodic".
struct PeriodicBox {
    double width = std::numeric_limits<double>::infinity();  ///< period L along x

    /// Whether x is periodic at all.
    [[nodiscard]] bool periodic() const { return std::isfinite(width); }

    /// x brought back into [0, L).
    [[nodiscard]] double wrap(double x) const {
        if (!periodic()) return x;
        double w = x - width * std::floor(x / width);
        return w >= width ? w - width : w;  // floor round-off at x = −tiny
    }

    /// The minimum image of a separation vector: its x component in [−L/2, L/2].
    [[nodiscard]] Vec2 minimum_image(Vec2 d) const {
        if (periodic()) d.x() -= width * std::round(d.x() / width);
        return d;
    }
};

}  // namespace gouge
