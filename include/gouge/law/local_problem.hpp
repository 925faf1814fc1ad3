#pragma once
// The local problem of one contact (docs/method.md, "Contact laws"): U = b + W R, with
// R = (r_n, r_t[, m]) the local impulses, U = (ũ_n, u_t[, w]) the local
// velocities, b the "free" local velocity (all other impulses fixed) and W the
// contact's Delassus block: symmetric positive definite in the multibody
// solver; the case machinery below does not assume symmetry.
//
// The inelastic Signorini–Coulomb law and the rolling friction law
// (Estrada, Taboada & Radjai 2008) are finite unions of linear cases. Every
// case is a small linear solve plus sign and bound checks, so the local
// problem is solved exactly. This header holds the case machinery shared by
// the laws; each law header states its case order.
#include <algorithm>
#include <array>
#include <cmath>
#include <type_traits>
#include <cstdint>

namespace gouge {

/// Local vector of a contact with D unknowns: (normal, tangential[, rolling]).
template <int D>
using LocalVector = std::array<double, D>;

/// Row-major D×D Delassus block.
template <int D>
using LocalMatrix = std::array<double, D * D>;

/// One contact's local problem: find R with U = b + W R obeying the law.
template <int D>
struct LocalProblem {
    LocalMatrix<D> W{};   ///< Delassus block, row-major
    LocalVector<D> b{};   ///< free local velocity, gap term included in b[0]
    double mu = 0.0;      ///< sliding friction coefficient μ_s
    double roll_limit = 0.0;  ///< μ_r |ℓ| (D = 3 only): |m| ≤ roll_limit · r_n
};

/// What a law may read of a contact's geometry when its row is built.
struct ContactGeometry {
    double gap = 0.0;          ///< the gap at the predicted configuration (< 0: overlap)
    double rolling_arm = 0.0;  ///< |ℓ|, the lever of rolling resistance
};

/// The state a tangential (or rolling) unknown is in for one case.
enum class Mode : std::uint8_t {
    stick,     ///< relative velocity zero, impulse inside its bound
    positive,  ///< relative velocity > 0, impulse = −bound
    negative,  ///< relative velocity < 0, impulse = +bound
};

/// Which case of the law a local solution satisfies.
struct LocalCase {
    bool open = true;              ///< R = 0
    Mode tangential = Mode::stick;  ///< sliding state (when closed)
    Mode rolling = Mode::stick;     ///< rolling state (when closed, D = 3)
};

/// Relative tolerance of the case checks: a case is admissible when every
/// sign and bound holds to this fraction of the problem's scales.
inline constexpr double local_case_tolerance = 1e-13;

/// U = b + W R.
template <int D>
[[nodiscard]] inline LocalVector<D> local_velocity(const LocalProblem<D>& p, const std::type_identity_t<LocalVector<D>>& R) {
    LocalVector<D> U = p.b;
    for (int r = 0; r < D; ++r)
        for (int c = 0; c < D; ++c) U[r] += p.W[r * D + c] * R[c];
    return U;
}

/// Scales for relative checks: a velocity |b|∞ and an impulse |b|∞ / W_nn.
template <int D>
struct LocalScales {
    double velocity;
    double impulse;
    explicit LocalScales(const LocalProblem<D>& p) {
        double v = 0.0;
        for (double x : p.b) v = std::max(v, std::abs(x));
        velocity = v > 0.0 ? v : 1.0;
        impulse = velocity / p.W[0];
    }
};

/// How far R, U are from satisfying the closed case `c` (0 when admissible):
/// the sum of sign and bound violations, each relative to its scale.
template <int D>
[[nodiscard]] inline double case_violation(const LocalProblem<D>& p, const std::type_identity_t<LocalVector<D>>& R,
                                           const std::type_identity_t<LocalVector<D>>& U, const LocalCase& c,
                                           const LocalScales<D>& s) {
    auto excess = [](double x) { return x > 0.0 ? x : 0.0; };
    if (c.open) return excess(-U[0]) / s.velocity;
    const double ri = std::max(s.impulse, std::abs(R[0]));
    double v = excess(-R[0]) / ri;
    auto check = [&](Mode m, double r, double u, double bound) {
        switch (m) {
            case Mode::stick: v += excess(std::abs(r) - bound) / ri; break;
            case Mode::positive: v += excess(-u) / s.velocity; break;
            case Mode::negative: v += excess(u) / s.velocity; break;
        }
    };
    check(c.tangential, R[1], U[1], p.mu * R[0]);
    if constexpr (D == 3) check(c.rolling, R[2], U[2], p.roll_limit * R[0]);
    return v;
}

/// Whether R, U satisfy the closed case `c`: case_violation(p, R, U, c,
/// LocalScales(p)) ≤ local_case_tolerance with both sides multiplied by the
/// (positive) scales, so that the test makes no division (a solve's hot path
/// has four fewer). With V the velocity scale and r_i = max(V / W_nn, |r_n|),
///   Σ e_impulse / r_i + Σ e_velocity / V ≤ tol
///   ⇔ V W_nn Σ e_impulse + (r_i W_nn) Σ e_velocity ≤ tol (r_i W_nn) V.
/// Needs W_nn > 0 (else the test of case_violation itself is made).
template <int D>
[[nodiscard]] inline bool case_admissible(const LocalProblem<D>& p, const std::type_identity_t<LocalVector<D>>& R,
                                          const std::type_identity_t<LocalVector<D>>& U, const LocalCase& c) {
    const double wnn = p.W[0];
    if (c.open || !(wnn > 0.0)) return case_violation(p, R, U, c, LocalScales<D>(p)) <= local_case_tolerance;
    auto excess = [](double x) { return x > 0.0 ? x : 0.0; };
    double v = 0.0;
    for (double x : p.b) v = std::max(v, std::abs(x));
    const double velocity = v > 0.0 ? v : 1.0;
    const double ri_wnn = std::max(velocity, std::abs(R[0]) * wnn);
    double e_impulse = excess(-R[0]), e_velocity = 0.0;
    auto check = [&](Mode m, double r, double u, double bound) {
        switch (m) {
            case Mode::stick: e_impulse += excess(std::abs(r) - bound); break;
            case Mode::positive: e_velocity += excess(-u); break;
            case Mode::negative: e_velocity += excess(u); break;
        }
    };
    check(c.tangential, R[1], U[1], p.mu * R[0]);
    if constexpr (D == 3) check(c.rolling, R[2], U[2], p.roll_limit * R[0]);
    return velocity * wnn * e_impulse + ri_wnn * e_velocity <= local_case_tolerance * ri_wnn * velocity;
}

namespace detail {

/// Solves the k×k system A z = y (k ≤ 3) by Gaussian elimination with partial
/// pivoting; false when a pivot is zero (the case has no unique solution).
inline bool solve_small(int k, double A[3][3], double y[3], double z[3]) {
    for (int col = 0; col < k; ++col) {
        int piv = col;
        for (int r = col + 1; r < k; ++r)
            if (std::abs(A[r][col]) > std::abs(A[piv][col])) piv = r;
        if (!(std::abs(A[piv][col]) > 0.0)) return false;
        if (piv != col) {
            for (int c = 0; c < k; ++c) std::swap(A[col][c], A[piv][c]);
            std::swap(y[col], y[piv]);
        }
        for (int r = col + 1; r < k; ++r) {
            const double f = A[r][col] / A[col][col];
            for (int c = col; c < k; ++c) A[r][c] -= f * A[col][c];
            y[r] -= f * y[col];
        }
    }
    for (int r = k - 1; r >= 0; --r) {
        double s = y[r];
        for (int c = r + 1; c < k; ++c) s -= A[r][c] * z[c];
        z[r] = s / A[r][r];
    }
    return true;
}

}  // namespace detail

/// Solves the closed case C (known at compile time, so that the compiler
/// reduces it to its closed form): the normal row and the row of every
/// sticking unknown are zero; a sliding (rolling) unknown is ∓ its bound times
/// r_n. Returns false when the case's linear system is singular.
template <int D, LocalCase C>
[[nodiscard]] inline bool solve_fixed_case(const LocalProblem<D>& p, std::type_identity_t<LocalVector<D>>& R) {
    static_assert(!C.open);
    constexpr Mode modes[2] = {C.tangential, C.rolling};
    constexpr int k = 1 + (modes[0] == Mode::stick ? 1 : 0) + (D == 3 && modes[1] == Mode::stick ? 1 : 0);
    const double bounds[2] = {p.mu, p.roll_limit};
    double E[3][3] = {};
    int rows[3] = {0, 0, 0};
    int col = 1;
    E[0][0] = 1.0;
    for (int a = 1; a < D; ++a) {
        if (modes[a - 1] == Mode::stick) {
            E[a][col] = 1.0;
            rows[col++] = a;
        } else {
            E[a][0] = (modes[a - 1] == Mode::positive ? -1.0 : 1.0) * bounds[a - 1];
        }
    }
    double A[3][3] = {}, y[3] = {}, z[3] = {};
    for (int r = 0; r < k; ++r) {
        y[r] = -p.b[rows[r]];
        for (int c = 0; c < k; ++c) {
            double sum = 0.0;
            for (int q = 0; q < D; ++q) sum += p.W[rows[r] * D + q] * E[q][c];
            A[r][c] = sum;
        }
    }
    if constexpr (k == 1) {
        if (!(std::abs(A[0][0]) > 0.0)) return false;
        z[0] = y[0] / A[0][0];
    } else if constexpr (k == 2) {
        const double det = A[0][0] * A[1][1] - A[0][1] * A[1][0];
        if (!(std::abs(det) > 0.0)) return false;
        z[0] = (y[0] * A[1][1] - A[0][1] * y[1]) / det;
        z[1] = (A[0][0] * y[1] - A[1][0] * y[0]) / det;
    } else {
        if (!detail::solve_small(k, A, y, z)) return false;
    }
    for (int a = 0; a < D; ++a) {
        double sum = 0.0;
        for (int c = 0; c < k; ++c) sum += E[a][c] * z[c];
        R[a] = sum;
    }
    return true;
}

/// Exact local solution by enumeration: the open case, then the closed cases
/// Cs in their order; the first admissible case wins (the laws can have several
/// solutions when W is far from diagonal and μ is large), and when round-off
/// leaves none admissible the least-violating one is returned.
template <int D, LocalCase... Cs>
[[nodiscard]] inline LocalVector<D> solve_by_fixed_cases(const LocalProblem<D>& p) {
    if (p.b[0] >= 0.0) {
        return LocalVector<D>{};
    }
    const LocalScales<D> s(p);
    LocalVector<D> best{}, result{};
    double best_violation = INFINITY;
    bool found = false;
    auto attempt = [&]<LocalCase C>() {
        LocalVector<D> R{};
        if (!solve_fixed_case<D, C>(p, R)) return false;
        const double v = case_violation(p, R, local_velocity(p, R), C, s);
        if (v <= local_case_tolerance) {
            result = R;
            return true;
        }
        if (v < best_violation) {
            best_violation = v;
            best = R;
        }
        return false;
    };
    found = (attempt.template operator()<Cs>() || ...);
    if (found) return result;
    return best;
}

}  // namespace gouge
