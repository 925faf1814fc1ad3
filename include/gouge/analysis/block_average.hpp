#pragma once
// Standard error of the mean of a correlated time series by block averaging
// (Flyvbjerg & Petersen, J. Chem. Phys. 91, 461, 1989). The series is halved
// repeatedly by averaging neighbouring pairs; at level k (blocks of B = 2^k
// samples, n_k of them) the error estimate is s_k = sqrt(c₀,k / (n_k − 1)),
// c₀,k the blocks' (biased) variance. s_k grows with B while blocks are
// correlated and levels off once they are not. The level kept is the smallest
// with B³ > 2 n₀ (s_k / s₀)⁴ (Lee, Kent & Needs, Phys. Rev. B 84, 245112,
// 2011, §III.A): a block long against the correlation time it implies. If no
// level meets it the series is too short for its correlations; the largest
// levels' largest estimate is returned and `plateau` is false.
//
// The statistical inefficiency g = (s_k / s₀)² is the number of samples per
// independent sample; g times the sampling interval is the correlation span.
#include <cmath>
#include <cstddef>
#include <vector>

namespace gouge {

/// The mean of a series and its standard error.
struct BlockAverage {
    double mean = NAN;           ///< sample mean
    double std = NAN;            ///< (population) standard deviation of the samples
    double sem = NAN;            ///< standard error of the mean
    double sem_error = NAN;      ///< the standard error of sem itself, sem / sqrt(2 (blocks − 1))
    double naive_sem = NAN;      ///< std / sqrt(n − 1): the error if the samples were independent
    double inefficiency = NAN;   ///< g = (sem / naive_sem)², samples per independent sample (≥ 1)
    std::size_t block = 0;       ///< block length (samples) of the level kept
    std::size_t samples = 0;     ///< n
    bool plateau = false;        ///< whether a level met the criterion (else sem is a lower bound)
};

/// Block-averaged mean and standard error of `x` (NaN-free).
inline BlockAverage block_average(std::vector<double> x) {
    BlockAverage out;
    out.samples = x.size();
    if (x.empty()) return out;
    auto moments = [](const std::vector<double>& v, double& mean, double& var) {
        double s = 0.0;
        for (double y : v) s += y;
        mean = s / static_cast<double>(v.size());
        double s2 = 0.0;
        for (double y : v) s2 += (y - mean) * (y - mean);
        var = s2 / static_cast<double>(v.size());
    };
    double var0 = 0.0;
    moments(x, out.mean, var0);
    out.std = std::sqrt(var0);
    if (x.size() < 2) return out;
    const double n0 = static_cast<double>(x.size());
    out.naive_sem = std::sqrt(var0 / (n0 - 1.0));
    out.sem = out.naive_sem;
    out.block = 1;
    if (!(out.naive_sem > 0.0)) {  // a constant series
        out.sem = 0.0;
        out.sem_error = 0.0;
        out.inefficiency = 1.0;
        out.plateau = true;
        return out;
    }
    std::size_t block = 1;
    double largest = out.naive_sem;
    std::size_t largest_block = 1;
    std::size_t blocks = x.size(), largest_blocks = x.size();
    while (x.size() >= 4) {
        double mean = 0.0, var = 0.0;
        moments(x, mean, var);
        const double s = std::sqrt(var / (static_cast<double>(x.size()) - 1.0));
        const double b = static_cast<double>(block);
        if (s > largest) {
            largest = s;
            largest_block = block;
            largest_blocks = x.size();
        }
        if (b * b * b > 2.0 * n0 * std::pow(s / out.naive_sem, 4)) {
            out.sem = s;
            out.block = block;
            out.plateau = true;
            blocks = x.size();
            break;
        }
        std::vector<double> half(x.size() / 2);
        for (std::size_t k = 0; k < half.size(); ++k) half[k] = 0.5 * (x[2 * k] + x[2 * k + 1]);
        x = std::move(half);
        block *= 2;
    }
    if (!out.plateau) {
        out.sem = largest;  // the largest estimate seen: still a lower bound
        out.block = largest_block;
        blocks = largest_blocks;
    }
    // the blocks' means are nearly independent: the standard deviation of s_k (Flyvbjerg & Petersen 1989)
    out.sem_error = out.sem / std::sqrt(2.0 * (static_cast<double>(blocks) - 1.0));
    out.inefficiency = std::max(1.0, (out.sem / out.naive_sem) * (out.sem / out.naive_sem));
    return out;
}

}  // namespace gouge
