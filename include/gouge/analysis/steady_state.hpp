#pragma once
// Steady-state statistics: mean and standard deviation of a time series over
// the samples whose strain lies in the last half of the total strain (the
// study averages over the last 50 % of γ).
#include <cmath>
#include <cstddef>
#include <vector>

namespace gouge {

/// Mean and (population) standard deviation of a set of samples.
struct MeanStd {
    double mean = NAN;
    double std = NAN;
    std::size_t samples = 0;
};

/// Statistics of values[k] over the samples with from_strain ≤ strain[k] < to_strain.
inline MeanStd statistics_from(const std::vector<double>& strain, const std::vector<double>& values,
                               double from_strain, double to_strain = INFINITY) {
    MeanStd m;
    double s = 0.0, s2 = 0.0;
    for (std::size_t k = 0; k < values.size() && k < strain.size(); ++k) {
        if (strain[k] < from_strain || strain[k] >= to_strain || !std::isfinite(values[k])) continue;
        s += values[k];
        s2 += values[k] * values[k];
        ++m.samples;
    }
    if (m.samples == 0) return m;
    const double n = static_cast<double>(m.samples);
    m.mean = s / n;
    m.std = std::sqrt(std::max(0.0, s2 / n - m.mean * m.mean));
    return m;
}

}  // namespace gouge
