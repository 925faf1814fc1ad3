#pragma once
// Probability density of the normalised normal forces x = f_n/⟨f_n⟩ (each
// snapshot normalised by its own mean over the force-bearing contacts) and its
// two regimes (Radjai et al., PRL 77, 1996; docs/method.md, "What is measured"):
//   P(x) ∝ x^(−α)        below the mean (a power law),
//   P(x) ∝ e^(β(1 − x))  above it (an exponential).
// α is the slope of ln P against ln x over logarithmic classes of
// [alpha_from, alpha_to]; β the slope of ln P against x over linear classes
// of [beta_from, beta_to]; both by least squares weighted by the class counts
// (the variance of ln(count) is about 1/count); classes with fewer than
// `min_count` forces are left out. Their standard errors are batch means
// (Flyvbjerg & Petersen 1989, with a fixed number of blocks): the forces, in
// the order they were added, fall into `batches` consecutive parts of the
// averaging window; each part is fitted alone, and the standard error is the
// parts' standard deviation over √batches (a lower bound if a part is shorter
// than the forces' correlation time).
#include <algorithm>
#include <cmath>
#include <vector>

#include "gouge/analysis/block_average.hpp"
#include "gouge/analysis/contact_forces.hpp"
#include "gouge/core/error.hpp"

namespace gouge {

/// The fit ranges (in units of ⟨f_n⟩) and classes of the two regimes.
struct ForcePdfFitSettings {
    double alpha_from = 0.02, alpha_to = 0.5;  ///< power-law range
    int alpha_classes = 12;                    ///< logarithmic classes in it
    double beta_from = 1.0, beta_to = 4.0;     ///< exponential range
    int beta_classes = 12;                     ///< linear classes in it
    double min_count = 10.0;                   ///< fewest forces in a class that is fitted
};

/// The fitted exponents and what they were fitted on.
struct ForcePdfFit {
    double alpha = NAN, beta = NAN;
    int alpha_points = 0, beta_points = 0;  ///< classes used
    double alpha_sem = NAN, beta_sem = NAN;  ///< standard errors by batch means (fit_with_errors)
    int batches = 0;                         ///< parts whose fits gave them (0: none computed)
    ForcePdfFitSettings settings;
};

/// One class of the density: [from, to), its density and count.
struct DensityClass {
    double from = 0.0, to = 0.0, density = 0.0;
    std::size_t count = 0;
};

/// Accumulates normalised normal forces over snapshots and fits α and β.
class ForcePdf {
public:
    /// Adds one snapshot's forces, normalised by their mean.
    void add(const std::vector<PairForce>& forces) {
        double sum = 0.0;
        for (const auto& f : forces) sum += f.fn;
        if (forces.empty() || !(sum > 0.0)) return;
        const double mean = sum / static_cast<double>(forces.size());
        for (const auto& f : forces) x_.push_back(static_cast<float>(f.fn / mean));
        sorted_ = false;
    }
    /// Adds one value of f_n/⟨f_n⟩ (already normalised).
    void add_normalised(double x) {
        if (x > 0.0 && std::isfinite(x)) x_.push_back(static_cast<float>(x));
        sorted_ = false;
    }
    /// The values accumulated, in the order added (for a checkpoint).
    [[nodiscard]] const std::vector<float>& values() const { return x_; }
    /// Replaces the values by `v` (from values()).
    void restore(std::vector<float> v) {
        x_ = std::move(v);
        sorted_ = false;
    }
    /// Number of forces accumulated.
    [[nodiscard]] std::size_t size() const { return x_.size(); }

    /// Density over the classes with the given edges (increasing).
    [[nodiscard]] std::vector<DensityClass> density(const std::vector<double>& edges) const {
        std::vector<DensityClass> out;
        if (edges.size() < 2 || x_.empty()) return out;
        const std::vector<float>& x = sorted();
        const double n = static_cast<double>(x.size());
        for (std::size_t k = 0; k + 1 < edges.size(); ++k) {
            const auto lo = std::lower_bound(x.begin(), x.end(), static_cast<float>(edges[k]));
            const auto hi = std::lower_bound(x.begin(), x.end(), static_cast<float>(edges[k + 1]));
            const auto c = static_cast<std::size_t>(hi - lo);
            out.push_back({edges[k], edges[k + 1], static_cast<double>(c) / (n * (edges[k + 1] - edges[k])), c});
        }
        return out;
    }

    /// Fits α and β over the ranges of `s`.
    [[nodiscard]] ForcePdfFit fit(const ForcePdfFitSettings& s = {}) const {
        require(s.alpha_from > 0.0 && s.alpha_to > s.alpha_from, "force PDF: need 0 < alpha_from < alpha_to");
        require(s.beta_to > s.beta_from, "force PDF: need beta_from < beta_to");
        require(s.alpha_classes >= 2 && s.beta_classes >= 2, "force PDF: need at least 2 classes per range");
        ForcePdfFit f;
        f.settings = s;
        std::vector<double> edges;
        for (int k = 0; k <= s.alpha_classes; ++k)
            edges.push_back(s.alpha_from * std::pow(s.alpha_to / s.alpha_from, double(k) / s.alpha_classes));
        f.alpha = -slope(density(edges), true, s.min_count, f.alpha_points);
        edges.clear();
        for (int k = 0; k <= s.beta_classes; ++k)
            edges.push_back(s.beta_from + (s.beta_to - s.beta_from) * double(k) / s.beta_classes);
        f.beta = -slope(density(edges), false, s.min_count, f.beta_points);
        return f;
    }

    /// fit(), with α's and β's standard errors by batch means over `batches`
    /// consecutive parts (none when a part would hold fewer than 1000 forces
    /// or a part's fit fails).
    [[nodiscard]] ForcePdfFit fit_with_errors(const ForcePdfFitSettings& s = {}, int batches = 8) const {
        require(batches >= 2, "force PDF: need at least 2 batches for a standard error");
        ForcePdfFit f = fit(s);
        const std::size_t n = x_.size(), k = static_cast<std::size_t>(batches);
        if (n / k < 1000) return f;
        std::vector<double> a, b;
        for (std::size_t part = 0; part < k; ++part) {
            ForcePdf p;
            p.x_.assign(x_.begin() + static_cast<std::ptrdiff_t>(n * part / k),
                        x_.begin() + static_cast<std::ptrdiff_t>(n * (part + 1) / k));
            const ForcePdfFit pf = p.fit(s);
            a.push_back(pf.alpha);
            b.push_back(pf.beta);
        }
        // the parts are independent by construction: the plain standard error of their mean (NaN if a fit failed)
        f.alpha_sem = block_average(a).naive_sem;
        f.beta_sem = block_average(b).naive_sem;
        f.batches = batches;
        return f;
    }

private:
    // weighted least-squares slope of ln(density) against ln(x) or x
    static double slope(const std::vector<DensityClass>& d, bool log_x, double min_count, int& used) {
        double sw = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
        used = 0;
        for (const auto& c : d) {
            if (static_cast<double>(c.count) < min_count) continue;
            const double x = log_x ? 0.5 * (std::log(c.from) + std::log(c.to)) : 0.5 * (c.from + c.to);
            const double y = std::log(c.density), w = static_cast<double>(c.count);
            sw += w, sx += w * x, sy += w * y, sxx += w * x * x, sxy += w * x * y;
            ++used;
        }
        const double det = sw * sxx - sx * sx;
        if (used < 2 || !(det > 0.0)) return NAN;
        return (sw * sxy - sx * sy) / det;
    }
    // the values sorted (a cached copy: x_ keeps the order of the window)
    const std::vector<float>& sorted() const {
        if (!sorted_) {
            sorted_x_ = x_;
            std::sort(sorted_x_.begin(), sorted_x_.end());
            sorted_ = true;
        }
        return sorted_x_;
    }
    std::vector<float> x_;
    mutable std::vector<float> sorted_x_;
    mutable bool sorted_ = false;
};

}  // namespace gouge
