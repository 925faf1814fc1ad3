#pragma once
// Fabric and force anisotropies (Rothenburg & Bathurst 1989; Radjai et al.
// 1998; docs/method.md, "What is measured"): the lowest Fourier modes of the contact orientations
// P(θ), the mean normal force ⟨f_n⟩(θ) and the mean tangential force ⟨f_t⟩(θ),
//   P(θ)      = (1/π) [1 + a_c cos 2(θ − θ_c)],
//   ⟨f_n⟩(θ)  = f₀ [1 + a_n cos 2(θ − θ_n)],
//   ⟨f_t⟩(θ)  = −f₀ a_t sin 2(θ − θ_t),
// θ ∈ [0, π) (a normal and its opposite are one orientation; f_n and f_t do
// not change when i and j swap). Two estimators on the same contacts:
//
// * tensors: F = ⟨n⊗n⟩, χⁿ = ⟨f_n n⊗n⟩/⟨f_n⟩, χ = χⁿ + ⟨f_t sym(n⊗t)⟩/⟨f_n⟩,
//   with A(T) = 2(T₁ − T₂)/(T₁ + T₂) from the principal values. The study's
//   definitions (Estrada et al. 2011, after Radjai et al. 1998 and Azéma et al.
//   2007) are the first-order ones,
//     a_c = A(F),  a_n = A(χⁿ) − A(F),  a_t = A(χ) − A(χⁿ),
//   and the harmonic prediction of the shear strength q/p ≈ (a_c + a_n + a_t)/2
//   = A(χ)/2 goes with them. The Fourier model above gives exactly
//   A(χⁿ) = (a_c + a_n)/(1 + a_c a_n/2) and A(χ) = (a_c + a_n + a_t)/(1 + a_c a_n/2);
//   gouge also inverts these (`Anisotropy::exact`), a different quantity whose
//   consistent prediction is (a_c + a_n + a_t) / (2 (1 + a_c a_n/2)). The two
//   differ at second order: a_n by about a_c a_n (a_c + a_n)/2.
// * histograms: P(θ), ⟨f_n⟩(θ) and ⟨f_t⟩(θ) in `bins` classes of θ, fitted by
//   linear least squares to the three forms above (P with its bin integrals):
//   estimates of the model's coefficients, so they agree with `exact`.
#include <cmath>
#include <vector>

#include <Eigen/Dense>

#include "gouge/analysis/contact_forces.hpp"
#include "gouge/core/error.hpp"

namespace gouge {

/// The three anisotropies of the Fourier model, as the exact inversion of the
/// tensors (or the histogram fits) estimate them.
struct FourierAnisotropy {
    double a_c = 0.0, a_n = 0.0, a_t = 0.0;
    /// (a_c + a_n + a_t) / (2 (1 + a_c a_n / 2)): the model's own q/p, as A(χ)/2.
    [[nodiscard]] double harmonic_q_over_p() const { return 0.5 * (a_c + a_n + a_t) / (1.0 + 0.5 * a_c * a_n); }
};

/// Anisotropies and their directions (radians, in [0, π)). a_c, a_n, a_t are
/// the study's first-order values (from the tensors) or the fitted
/// coefficients (from the histograms); `exact` the tensors' exact inversion.
struct Anisotropy {
    double a_c = 0.0, a_n = 0.0, a_t = 0.0;
    double theta_c = 0.0, theta_n = 0.0, theta_t = 0.0;
    double mean_fn = 0.0;   ///< ⟨f_n⟩ over the contacts
    std::size_t contacts = 0;
    FourierAnisotropy exact;  ///< the exact inversion of the tensors (anisotropy_from_tensors only)
    /// (a_c + a_n + a_t) / 2.
    [[nodiscard]] double harmonic_q_over_p() const { return 0.5 * (a_c + a_n + a_t); }
};

namespace detail {

inline double orientation(const Vec2& n) {  // θ ∈ [0, π)
    double t = std::atan2(n.y(), n.x());
    if (t < 0.0) t += M_PI;
    if (t >= M_PI) t -= M_PI;
    return t;
}

// A(T) of a symmetric 2×2 tensor and the direction of its major axis.
inline void tensor_anisotropy(double xx, double xy, double yy, double& a, double& theta) {
    const double tr = xx + yy, dev = std::hypot(0.5 * (xx - yy), xy);
    a = tr != 0.0 ? 4.0 * dev / tr : 0.0;
    theta = 0.5 * std::atan2(2.0 * xy, xx - yy);
    if (theta < 0.0) theta += M_PI;
}

// θ of the mode c cos 2θ + s sin 2θ = |.| cos 2(θ − θ₀).
inline double mode_direction(double c, double s) {
    double t = 0.5 * std::atan2(s, c);
    if (t < 0.0) t += M_PI;
    return t;
}

}  // namespace detail

/// Anisotropies from the fabric and force tensors.
inline Anisotropy anisotropy_from_tensors(const std::vector<PairForce>& forces) {
    Anisotropy a;
    double F[3] = {0, 0, 0}, Xn[3] = {0, 0, 0}, X[3] = {0, 0, 0}, fsum = 0.0;
    for (const auto& f : forces) {
        const double nx = f.normal.x(), ny = f.normal.y(), tx = -ny, ty = nx;
        F[0] += nx * nx, F[1] += nx * ny, F[2] += ny * ny;
        Xn[0] += f.fn * nx * nx, Xn[1] += f.fn * nx * ny, Xn[2] += f.fn * ny * ny;
        X[0] += f.ft * nx * tx, X[1] += 0.5 * f.ft * (nx * ty + ny * tx), X[2] += f.ft * ny * ty;
        fsum += f.fn;
    }
    a.contacts = forces.size();
    if (forces.empty() || !(fsum > 0.0)) return a;
    a.mean_fn = fsum / static_cast<double>(forces.size());
    for (int k = 0; k < 3; ++k) X[k] += Xn[k];
    double An = 0.0, A = 0.0, theta_total = 0.0;
    detail::tensor_anisotropy(F[0], F[1], F[2], a.a_c, a.theta_c);
    detail::tensor_anisotropy(Xn[0], Xn[1], Xn[2], An, a.theta_n);
    detail::tensor_anisotropy(X[0], X[1], X[2], A, theta_total);
    a.a_n = An - a.a_c;  // first order: the study's definitions
    a.a_t = A - An;
    a.theta_t = theta_total;
    a.exact.a_c = a.a_c;  // the exact inversion of the Fourier model
    a.exact.a_n = (An - a.a_c) / (1.0 - 0.5 * a.a_c * An);
    a.exact.a_t = (A - An) * (1.0 + 0.5 * a.a_c * a.exact.a_n);
    return a;
}

/// Anisotropies from least-squares fits of the angular histograms.
inline Anisotropy anisotropy_from_histograms(const std::vector<PairForce>& forces, int bins = 36) {
    require(bins >= 6, "anisotropy: need at least 6 angular classes");
    Anisotropy a;
    a.contacts = forces.size();
    if (forces.size() < 3) return a;
    const double width = M_PI / bins;
    std::vector<double> count(bins, 0.0), fn(bins, 0.0), ft(bins, 0.0);
    double fsum = 0.0;
    for (const auto& f : forces) {
        const int k = std::min(bins - 1, static_cast<int>(detail::orientation(f.normal) / width));
        count[k] += 1.0;
        fn[k] += f.fn;
        ft[k] += f.ft;
        fsum += f.fn;
    }
    a.mean_fn = fsum / static_cast<double>(forces.size());
    const double total = static_cast<double>(forces.size());
    // P: the fraction in class k is ∫ P over the class = c₀ Δ/π + (A S_k + B C_k)/π
    Eigen::MatrixXd M(bins, 3);
    Eigen::VectorXd y(bins);
    for (int k = 0; k < bins; ++k) {
        const double lo = k * width, hi = lo + width;
        M(k, 0) = width / M_PI;
        M(k, 1) = 0.5 * (std::sin(2 * hi) - std::sin(2 * lo)) / M_PI;
        M(k, 2) = 0.5 * (std::cos(2 * lo) - std::cos(2 * hi)) / M_PI;
        y(k) = count[k] / total;
    }
    const Eigen::Vector3d p = M.colPivHouseholderQr().solve(y);
    a.a_c = std::hypot(p(1), p(2)) / p(0);
    a.theta_c = detail::mode_direction(p(1), p(2));
    // ⟨f_n⟩ and ⟨f_t⟩ per class, at the class centres, over the classes with contacts
    std::vector<int> used;
    for (int k = 0; k < bins; ++k)
        if (count[k] > 0.0) used.push_back(k);
    if (used.size() < 3) return a;
    Eigen::MatrixXd G(used.size(), 3);
    Eigen::VectorXd yn(used.size()), yt(used.size());
    for (std::size_t r = 0; r < used.size(); ++r) {
        const int k = used[r];
        const double c = (k + 0.5) * width;
        G(r, 0) = 1.0;
        G(r, 1) = std::cos(2 * c);
        G(r, 2) = std::sin(2 * c);
        yn(r) = fn[k] / count[k];
        yt(r) = ft[k] / count[k];
    }
    const auto qr = G.colPivHouseholderQr();
    const Eigen::Vector3d n = qr.solve(yn), t = qr.solve(yt);
    const double f0 = n(0);
    if (!(f0 > 0.0)) return a;
    a.a_n = std::hypot(n(1), n(2)) / f0;
    a.theta_n = detail::mode_direction(n(1), n(2));
    // −f₀ a_t sin 2(θ − θ_t) = f₀ a_t [sin 2θ_t cos 2θ − cos 2θ_t sin 2θ]
    a.a_t = std::hypot(t(1), t(2)) / f0;
    a.theta_t = detail::mode_direction(-t(2), t(1));
    return a;
}

}  // namespace gouge
