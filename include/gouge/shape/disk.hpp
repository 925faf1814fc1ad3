#pragma once
// The disk shape policy (docs/method.md, "Bodies"): area πR², I = mR²/2.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "gouge/core/error.hpp"
#include "gouge/core/types.hpp"
#include "gouge/shape/concepts.hpp"

namespace gouge {

/// A disk of radius R centred on its body's position.
struct Disk {
    double radius = 0.5;  ///< R

    /// Area πR².
    [[nodiscard]] double area() const { return std::numbers::pi * radius * radius; }
    /// I/m = R²/2 for a uniform disk.
    [[nodiscard]] double inertia_per_mass() const { return 0.5 * radius * radius; }
    /// Area of the part of the disk at `p` between the lines y = lo and y = hi
    /// (lo ≤ hi): the difference of two circular segments, A(η) = R² acos(−η/R)
    /// + η √(R² − η²) being the area below the height η above the centre.
    [[nodiscard]] double area_between(const Pose& p, double lo, double hi) const {
        auto below = [&](double y) {
            const double e = std::clamp(y - p.x.y(), -radius, radius);
            return radius * radius * std::acos(-e / radius) + e * std::sqrt(std::max(0.0, radius * radius - e * e));
        };
        return std::max(0.0, below(hi) - below(lo));
    }
    /// The disk is its own bounding circle.
    [[nodiscard]] double bounding_radius() const { return radius; }
    /// The disk of diameter d (the size a size distribution draws).
    static Disk from_diameter(double d) {
        require(d > 0.0, "gouge::Disk: the diameter must be positive");
        return Disk{0.5 * d};
    }
};

static_assert(Shape<Disk>);

}  // namespace gouge
