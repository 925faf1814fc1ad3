#pragma once
// Coulomb sliding friction plus the rolling friction law of Estrada, Taboada
// & Radjai (Phys. Rev. E 78, 021301, 2008), as used by Estrada et al. (2011):
// 3 unknowns per contact, R = (r_n, r_t, m), U = (ũ_n, u_t, w), w = ω_i − ω_j.
//   Signorini and Coulomb as in coulomb.hpp, and
//   |m| ≤ μ_r |ℓ| r_n, w = 0 if |m| < μ_r |ℓ| r_n, m = −μ_r |ℓ| r_n sign(w) if w ≠ 0,
// ℓ the branch vector. Exact local solve over the cases, in order: open;
// then (tangential, rotational) = (stick, lock), (stick, roll±), (slide±, lock),
// (slide±, roll±); the first admissible wins (see solve_by_fixed_cases),
// except that when (stick, lock) exceeds a bound the case that bound names is
// tried first, and when that fails the case its own solution names (see
// solve): where several cases are admissible, the guessed one wins.
#include <cmath>

#include "gouge/core/error.hpp"
#include "gouge/law/concepts.hpp"
#include "gouge/law/cone_projection.hpp"
#include "gouge/law/local_problem.hpp"

namespace gouge {

/// Sliding friction μ_s and rolling friction μ_r (dimensionless: the torque
/// limit is μ_r |ℓ| r_n).
struct RollingFriction {
    static constexpr int dofs = 3;  ///< (r_n, r_t, m)
    double mu_s = 0.4;              ///< sliding friction coefficient
    double mu_r = 0.0;              ///< rolling friction coefficient

    RollingFriction(double sliding, double rolling) : mu_s(sliding), mu_r(rolling) {
        require(sliding >= 0.0 && std::isfinite(sliding), "RollingFriction: mu_s must be >= 0");
        require(rolling >= 0.0 && std::isfinite(rolling), "RollingFriction: mu_r must be >= 0");
    }
    /// What each contact of this law carries.
    struct Parameters {
        double mu = 0.0;          ///< μ_s
        double roll_limit = 0.0;  ///< the torque limit per unit normal impulse, μ_r |ℓ|
    };
    /// A contact's, from its rolling arm |ℓ|.
    [[nodiscard]] Parameters parameters(const ContactGeometry& g, double /*h*/) const { return {mu_s, mu_r * g.rolling_arm}; }

    /// The solver's entry: the exact local solve with a contact's parameters.
    [[nodiscard, gnu::always_inline]] static LocalVector<3> solve(LocalProblem<3> p, const Parameters& k) {
        p.mu = k.mu;
        p.roll_limit = k.roll_limit;
        return solve(p);
    }
    /// The nearest point of the contact's cone K = {|r_t| ≤ μ r_n, |m| ≤ μ_r |ℓ| r_n}
    /// to R (for the over-relaxed update of solver/nlgs.hpp).
    [[nodiscard]] static LocalVector<3> project(const LocalVector<3>& R, const Parameters& k) {
        const auto q = project_on_rolling_cone({R[0], R[1], R[2]}, k.mu, k.roll_limit);
        return {q[0], q[1], q[2]};
    }
    /// The natural-map residual with a contact's parameters.
    [[nodiscard]] static double natural_map_residual(LocalProblem<3> p, const Parameters& k, const LocalVector<3>& R,
                                                     double rho) {
        p.mu = k.mu;
        p.roll_limit = k.roll_limit;
        return natural_map_residual(p, R, rho);
    }

    /// The law's cases in their order of trial.
    static constexpr std::array<LocalCase, 10> cases{{
        {true, Mode::stick, Mode::stick},
        {false, Mode::stick, Mode::stick},
        {false, Mode::stick, Mode::positive},
        {false, Mode::stick, Mode::negative},
        {false, Mode::positive, Mode::stick},
        {false, Mode::negative, Mode::stick},
        {false, Mode::positive, Mode::positive},
        {false, Mode::positive, Mode::negative},
        {false, Mode::negative, Mode::positive},
        {false, Mode::negative, Mode::negative},
    }};

    /// Exact solution of the 3×3 local problem. The two commonest cases, open
    /// and (stick, lock), have closed forms (the latter by the adjugate of W);
    /// when (stick, lock) exceeds a bound, the case that bound names is tried
    /// next, then the case named by that one's solution
    /// (solve_after_failed_guess); the others go through solve_by_fixed_cases.
    /// No division but det W's and the guessed case's own (case_admissible).
    [[nodiscard, gnu::always_inline]] static LocalVector<3> solve(const LocalProblem<3>& p) {
        if (p.b[0] >= 0.0) {  // open: the common case of a separating contact, no solve
            return {0.0, 0.0, 0.0};
        }
        const auto& W = p.W;
        const double a = W[0], b = W[1], c = W[2], d = W[4], e = W[5], f = W[8];
        // adjugate of the symmetric [[a b c] [b d e] [c e f]]
        const double A = d * f - e * e, B = c * e - b * f, C = b * e - c * d;
        const double D = a * f - c * c, E = b * c - a * e, F = a * d - b * b;
        const double det = a * A + b * B + c * C;
        if (det > 0.0 && a > 0.0) {
            const double bn = p.b[0], bt = p.b[1], bw = p.b[2];
            const double minus_inv_det = -1.0 / det;  // one division, not three
            const double rn = (A * bn + B * bt + C * bw) * minus_inv_det;
            const double rt = (B * bn + D * bt + E * bw) * minus_inv_det;
            const double m = (C * bn + E * bt + F * bw) * minus_inv_det;
            // the bounds to eps = tol · max(−b_n / a, r_n), multiplied by a > 0: no division
            const double a_eps = local_case_tolerance * std::max(-bn, a * rn);
            const bool slides = a * (std::abs(rt) - p.mu * rn) > a_eps;
            const bool rolls = a * (std::abs(m) - p.roll_limit * rn) > a_eps;
            if (a * rn >= -a_eps && !slides && !rolls) return {rn, rt, m};
            // The bound that (stick, lock) exceeds names the likely case: the
            // exceeded impulse saturates with its own sign (r_t > μ r_n: u_t < 0,
            // Mode::negative). A guess that is admissible is a solution; the
            // enumeration below stays for the rest.
            if (rn > 0.0) {
                const Mode t = !slides ? Mode::stick : rt > 0.0 ? Mode::negative : Mode::positive;
                const Mode r = !rolls ? Mode::stick : m > 0.0 ? Mode::negative : Mode::positive;
                LocalVector<3> R;
                if (solve_case(p, t, r, R)) {
                    const LocalVector<3> U = local_velocity(p, R);
                    if (case_admissible(p, R, U, LocalCase{false, t, r})) return R;
                    return solve_after_failed_guess(p, t, r, R, U);
                }
            }
        }
        return solve_by_enumeration(p);
    }

    /// The rare rest of solve() (about one closed contact in twenty in a sheared
    /// packing), kept out of line so that the sweep's inlined solve stays small:
    /// a failed guess (t, r) with solution R, U names the next one the same way
    /// (one step of an active-set walk: a sticking unknown past its bound
    /// saturates with its sign, a saturated one whose velocity has the wrong
    /// sign sticks); then the enumeration.
    [[gnu::noinline]] static LocalVector<3> solve_after_failed_guess(const LocalProblem<3>& p, Mode t, Mode r,
                                                                    LocalVector<3> R, const LocalVector<3>& U) {
        const Mode t2 = next_mode(t, R[1], U[1], p.mu * R[0]);
        const Mode r2 = next_mode(r, R[2], U[2], p.roll_limit * R[0]);
        if ((t2 != t || r2 != r) && R[0] > 0.0 && try_case(p, t2, r2, R)) return R;
        return solve_by_enumeration(p);
    }

    /// The closed cases in their order of trial, the first admissible wins (solve_by_fixed_cases).
    [[gnu::noinline]] static LocalVector<3> solve_by_enumeration(const LocalProblem<3>& p) {
        return solve_by_fixed_cases<3, cases[1], cases[2], cases[3], cases[4], cases[5], cases[6], cases[7], cases[8],
                                    cases[9]>(p);
    }

    /// The mode of one unknown in the case that follows a failed case with mode
    /// `m`: stick past the bound → saturated with the impulse's sign; saturated
    /// with a velocity of the wrong sign → stick; else unchanged.
    [[nodiscard]] static Mode next_mode(Mode m, double r, double u, double bound) {
        switch (m) {
            case Mode::stick: return std::abs(r) <= bound ? Mode::stick : r > 0.0 ? Mode::negative : Mode::positive;
            case Mode::positive: return u < 0.0 ? Mode::stick : Mode::positive;
            case Mode::negative: return u > 0.0 ? Mode::stick : Mode::negative;
        }
        return m;
    }

    /// Solves the linear system of the closed case (t, r) into R; false when it is singular.
    [[nodiscard]] static bool solve_case(const LocalProblem<3>& p, Mode t, Mode r, LocalVector<3>& R) {
        return dispatch_case(t, r, [&]<LocalCase C>() { return solve_fixed_case<3, C>(p, R); });
    }

    /// Solves the closed case (t, r) into R; true when it is admissible.
    [[nodiscard]] static bool try_case(const LocalProblem<3>& p, Mode t, Mode r, LocalVector<3>& R) {
        return dispatch_case(t, r, [&]<LocalCase C>() {
            return solve_fixed_case<3, C>(p, R) && case_admissible(p, R, local_velocity(p, R), C);
        });
    }

    /// f.template operator()<LocalCase{false, t, r}>(): the closed case (t, r) known at compile time.
    template <class F>
    [[nodiscard]] static bool dispatch_case(Mode t, Mode r, F&& attempt) {
        auto with_rolling = [&]<Mode T>() {
            switch (r) {
                case Mode::stick: return attempt.template operator()<LocalCase{false, T, Mode::stick}>();
                case Mode::positive: return attempt.template operator()<LocalCase{false, T, Mode::positive}>();
                case Mode::negative: return attempt.template operator()<LocalCase{false, T, Mode::negative}>();
            }
            return false;
        };
        switch (t) {
            case Mode::stick: return with_rolling.template operator()<Mode::stick>();
            case Mode::positive: return with_rolling.template operator()<Mode::positive>();
            case Mode::negative: return with_rolling.template operator()<Mode::negative>();
        }
        return false;
    }

    /// |R − Π_K(R − ρ Ũ)|² with Ũ = (ũ_n + μ_s|u_t| + μ_r|ℓ||w|, u_t, w).
    [[nodiscard]] static double natural_map_residual(const LocalProblem<3>& p, const LocalVector<3>& R,
                                                     double rho) {
        const auto U = local_velocity(p, R);
        const std::array<double, 3> y{
            R[0] - rho * (U[0] + p.mu * std::abs(U[1]) + p.roll_limit * std::abs(U[2])),
            R[1] - rho * U[1], R[2] - rho * U[2]};
        const auto q = project_on_rolling_cone(y, p.mu, p.roll_limit);
        double e = 0.0;
        for (int a = 0; a < 3; ++a) e += (R[a] - q[a]) * (R[a] - q[a]);
        return e;
    }
};

static_assert(ContactLaw<RollingFriction>);

}  // namespace gouge
