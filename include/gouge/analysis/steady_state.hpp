#pragma once
// Steady-state statistics: the mean of a time series over the samples whose
// strain lies in a window (the study averages over the last 50 % of γ), its
// standard deviation, and its standard error by block averaging
// (block_average.hpp), which accounts for the samples' correlation.
#include <cmath>
#include <cstddef>
#include <vector>

#include "gouge/analysis/block_average.hpp"

namespace gouge {

/// Statistics of values[k] over the samples with from_strain ≤ strain[k] < to_strain
/// (non-finite values are left out).
inline BlockAverage statistics_from(const std::vector<double>& strain, const std::vector<double>& values,
                                    double from_strain, double to_strain = INFINITY) {
    std::vector<double> kept;
    for (std::size_t k = 0; k < values.size() && k < strain.size(); ++k)
        if (strain[k] >= from_strain && strain[k] < to_strain && std::isfinite(values[k])) kept.push_back(values[k]);
    return block_average(std::move(kept));
}

}  // namespace gouge
