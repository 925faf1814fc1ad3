#pragma once
// Diameters "uniformly distributed by volume fraction" in [d_min, d_max]
// (docs/method.md, "Bodies"): in 2D every diameter class holds the same total area, so the
// number density is ∝ d⁻²; inverse-CDF sampling gives
//   d = 1 / (1/d_min − u (1/d_min − 1/d_max)),  u uniform in [0, 1).
#include <cmath>
#include <random>

#include "gouge/core/error.hpp"

namespace gouge {

/// The study's size distribution, number density ∝ d⁻² on [d_min, d_max].
struct UniformByVolumeFraction {
    double d_min = 0.6;  ///< smallest diameter
    double d_max = 2.4;  ///< largest diameter

    UniformByVolumeFraction(double lo, double hi) : d_min(lo), d_max(hi) {
        require(lo > 0.0 && std::isfinite(hi), "size distribution: dmin must be positive");
        require(hi >= lo, "size distribution: dmin must not exceed dmax");
    }
    /// Diameter for u ∈ [0, 1).
    [[nodiscard]] double quantile(double u) const { return 1.0 / (1.0 / d_min - u * (1.0 / d_min - 1.0 / d_max)); }
    /// Draws a diameter.
    template <class Rng>
    double operator()(Rng& rng) const {
        return quantile(std::uniform_real_distribution<double>(0.0, 1.0)(rng));
    }
    /// Number mean E[d] = ln(d_max/d_min) / (1/d_min − 1/d_max) (d_min when equal).
    [[nodiscard]] double number_mean() const {
        return d_max == d_min ? d_min : std::log(d_max / d_min) / (1.0 / d_min - 1.0 / d_max);
    }
    /// E[d²] = (d_max − d_min) / (1/d_min − 1/d_max) (d_min² when equal).
    [[nodiscard]] double mean_square() const {
        return d_max == d_min ? d_min * d_min : (d_max - d_min) / (1.0 / d_min - 1.0 / d_max);
    }
};

}  // namespace gouge
