#pragma once
// Profiles across the height of a sheared cell, averaged over samples: the
// solid fraction ν(ξ), the mean velocity v_x(ξ)/V, the mean angular velocity
// ω(ξ)/γ̇ and the local shear rate (∂v_x/∂y)/γ̇, in classes of the reduced
// height ξ = (y − y₀)/H ∈ [0, 1) (y₀ the bottom of the cell, H its height, V
// the velocity imposed across it). Each particle counts in a class with the
// area of its part inside the class (Shape::area_between), so ν is exact and
// the velocities are area-weighted means. The local shear rate is the central
// difference of the v_x profile. Where the wall layers end and whether the
// flow localises can be read from them.
#include <algorithm>
#include <cmath>
#include <vector>

#include "gouge/core/error.hpp"
#include "gouge/solver/system.hpp"

namespace gouge {

/// Sums over samples of the profiles, class by class.
class HeightProfiles {
public:
    /// One row of the averaged profiles.
    struct Row {
        double xi = 0.0;               ///< class centre, (y − y₀)/H
        double solid_fraction = NAN;   ///< ν
        double vx_over_v = NAN;        ///< ⟨v_x⟩ / V
        double omega_over_rate = NAN;  ///< ⟨ω⟩ / γ̇
        double shear_rate = NAN;       ///< (∂⟨v_x⟩/∂y) / γ̇
    };

    /// `classes` classes of ξ.
    explicit HeightProfiles(int classes = 32) : n_(classes) {
        require(classes >= 3, "profiles: need at least 3 height classes");
        area_.assign(n_, 0.0);
        vx_.assign(n_, 0.0);
        w_.assign(n_, 0.0);
        band_area_.assign(n_, 0.0);
    }

    /// Adds the state of `sys` between y0 and y0 + H, with the width L, the
    /// imposed velocity V across the height and the shear rate γ̇. In a cell
    /// periodic in y (`periodic`: Lees–Edwards), the parts of the particles'
    /// images above and below (velocities v ± V) count too.
    template <Shape S>
    void add(const System<S>& sys, double y0, double H, double L, double V, double rate, bool periodic = false) {
        const double dy = H / n_;
        for (std::size_t i = 0; i < sys.particle_count(); ++i) {
            for (const int image : {0, -1, 1}) {
                if (image != 0 && !periodic) continue;
                Pose p = sys.pose[i];
                p.x.y() += image * H;
                const double vx = sys.motion[i].vx + image * V;
                const double r = sys.shape[i].bounding_radius();
                const int first = std::max(0, static_cast<int>(std::floor((p.x.y() - r - y0) / dy)));
                const int last = std::min(n_ - 1, static_cast<int>(std::floor((p.x.y() + r - y0) / dy)));
                for (int k = first; k <= last; ++k) {
                    const double a = sys.shape[i].area_between(p, y0 + k * dy, y0 + (k + 1) * dy);
                    area_[k] += a;
                    vx_[k] += a * vx / V;
                    w_[k] += a * sys.motion[i].w / rate;
                }
            }
        }
        for (int k = 0; k < n_; ++k) band_area_[k] += L * dy;
        height_ += H;
        ++samples_;
    }

    /// The averaged profiles (NaN where no sample or no particle).
    [[nodiscard]] std::vector<Row> rows() const {
        std::vector<Row> out(n_);
        for (int k = 0; k < n_; ++k) {
            out[k].xi = (k + 0.5) / n_;
            if (band_area_[k] > 0.0) out[k].solid_fraction = area_[k] / band_area_[k];
            if (area_[k] > 0.0) {
                out[k].vx_over_v = vx_[k] / area_[k];
                out[k].omega_over_rate = w_[k] / area_[k];
            }
        }
        // d(v_x/V)/dξ = (∂v_x/∂y) H / V = (∂v_x/∂y) / γ̇ with V = γ̇ H
        for (int k = 0; k < n_; ++k) {
            const int a = std::max(0, k - 1), b = std::min(n_ - 1, k + 1);
            out[k].shear_rate = (out[b].vx_over_v - out[a].vx_over_v) / ((b - a) / static_cast<double>(n_));
        }
        return out;
    }
    /// Samples added.
    [[nodiscard]] long samples() const { return samples_; }
    /// Mean height H of the samples.
    [[nodiscard]] double mean_height() const { return samples_ > 0 ? height_ / samples_ : NAN; }
    /// Number of classes.
    [[nodiscard]] int classes() const { return n_; }

    /// The sums, for a checkpoint.
    [[nodiscard]] std::vector<double> state() const {
        std::vector<double> s{static_cast<double>(n_), height_, static_cast<double>(samples_)};
        for (const auto* v : {&area_, &vx_, &w_, &band_area_}) s.insert(s.end(), v->begin(), v->end());
        return s;
    }
    /// Restores what state() gave.
    void restore(const std::vector<double>& s) {
        require(!s.empty() && s.size() == 3 + 4 * static_cast<std::size_t>(s[0]), "profiles: a malformed saved state");
        n_ = static_cast<int>(s[0]);
        height_ = s[1];
        samples_ = static_cast<long>(s[2]);
        std::size_t k = 3;
        for (auto* v : {&area_, &vx_, &w_, &band_area_}) {
            v->assign(s.begin() + static_cast<std::ptrdiff_t>(k), s.begin() + static_cast<std::ptrdiff_t>(k + n_));
            k += static_cast<std::size_t>(n_);
        }
    }

private:
    int n_;
    std::vector<double> area_, vx_, w_, band_area_;
    double height_ = 0.0;
    long samples_ = 0;
};

}  // namespace gouge
