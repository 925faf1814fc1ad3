#pragma once
// Euclidean projections onto the friction cones, for the natural-map residual
// (Alart & Curnier 1991; the fc2d/fc3d error measures of Siconos).
#include <algorithm>
#include <array>
#include <cmath>

namespace gouge {

/// Projection of y = (y_n, y_t) onto K = {|r_t| ≤ μ r_n}.
[[nodiscard]] inline std::array<double, 2> project_on_friction_cone(std::array<double, 2> y, double mu) {
    const double at = std::abs(y[1]);
    if (at <= mu * y[0]) return y;              // inside K
    if (mu * at <= -y[0]) return {0.0, 0.0};    // inside the polar cone
    const double s = (y[0] + mu * at) / (1.0 + mu * mu);  // onto the edge (1, ±μ)
    return {s, std::copysign(mu * s, y[1])};
}

/// Projection of y = (y_n, y_t, y_m) onto K = {|r_t| ≤ μ r_n, |m| ≤ L r_n}.
/// For a given r_n the optimal r_t, m are clamps of y_t, y_m, which leaves a
/// convex piecewise-quadratic problem in r_n ≥ 0 solved interval by interval.
[[nodiscard]] inline std::array<double, 3> project_on_rolling_cone(std::array<double, 3> y, double mu,
                                                                   double L) {
    const double at = std::abs(y[1]), am = std::abs(y[2]);
    const double kink_t = mu > 0.0 ? at / mu : INFINITY;  // above it r_t = y_t
    const double kink_m = L > 0.0 ? am / L : INFINITY;
    double r = 0.0;
    // f'(r)/2 = r(1 + μ²[r<kink_t] + L²[r<kink_m]) − (y_n + μ|y_t|[..] + L|y_m|[..])
    double lo = 0.0;
    const double k1 = std::min(kink_t, kink_m), k2 = std::max(kink_t, kink_m);
    const double edges[3] = {k1, k2, INFINITY};
    for (double hi : edges) {
        const double mid = std::isfinite(hi) ? 0.5 * (lo + hi) : lo + 1.0;
        const bool t_on = mid < kink_t, m_on = mid < kink_m;
        const double a = 1.0 + (t_on ? mu * mu : 0.0) + (m_on ? L * L : 0.0);
        const double c = y[0] + (t_on ? mu * at : 0.0) + (m_on ? L * am : 0.0);
        const double root = c / a;
        if (root <= hi || !std::isfinite(hi)) {
            r = std::max(root, lo);
            break;
        }
        lo = hi;
    }
    r = std::max(r, 0.0);
    return {r, std::clamp(y[1], -mu * r, mu * r), std::clamp(y[2], -L * r, L * r)};
}

}  // namespace gouge
