#pragma once
// Inelastic Signorini–Coulomb law (Moreau 1988; Jean 1999), 2 unknowns per
// contact: R = (r_n, r_t), U = (ũ_n, u_t).
//   r_n ≥ 0, ũ_n ≥ 0, r_n ũ_n = 0;
//   |r_t| ≤ μ r_n, u_t = 0 if |r_t| < μ r_n, r_t = −μ r_n sign(u_t) if u_t ≠ 0.
// Exact local solve: cases tried in the order open, stick, slide+ (u_t > 0),
// slide− (u_t < 0); the first admissible wins (see solve_by_fixed_cases).
// The block W need not be symmetric (the solver's are; the stand-alone
// problems of solver/fc2d_solvers.hpp, e.g. Siconos's slider-crank, are not).
#include <cmath>

#include "gouge/core/error.hpp"
#include "gouge/law/concepts.hpp"
#include "gouge/law/cone_projection.hpp"
#include "gouge/law/local_problem.hpp"

namespace gouge {

/// Coulomb sliding friction with coefficient μ_s and no rolling resistance.
struct Coulomb {
    static constexpr int dofs = 2;  ///< (r_n, r_t)
    double mu_s = 0.4;              ///< sliding friction coefficient

    explicit Coulomb(double mu = 0.4) : mu_s(mu) {
        require(mu >= 0.0 && std::isfinite(mu), "Coulomb: the friction coefficient must be >= 0");
    }
    /// What each contact of this law carries.
    struct Parameters {
        double mu = 0.0;  ///< μ_s
    };
    /// Every contact's: μ_s.
    [[nodiscard]] Parameters parameters(const ContactGeometry& /*g*/, double /*h*/) const { return {mu_s}; }

    /// The solver's entry: the exact local solve with a contact's parameters.
    [[nodiscard, gnu::always_inline]] static LocalVector<2> solve(LocalProblem<2> p, const Parameters& k) {
        p.mu = k.mu;
        return solve(p);
    }
    /// The nearest point of the contact's cone K = {|r_t| ≤ μ r_n} to R (for
    /// the over-relaxed update of solver/nlgs.hpp).
    [[nodiscard, gnu::always_inline]] static LocalVector<2> project(const LocalVector<2>& R, const Parameters& k) {
        const auto q = project_on_friction_cone({R[0], R[1]}, k.mu);
        return {q[0], q[1]};
    }
    /// The natural-map residual with a contact's parameters.
    [[nodiscard]] static double natural_map_residual(LocalProblem<2> p, const Parameters& k, const LocalVector<2>& R,
                                                     double rho) {
        p.mu = k.mu;
        return natural_map_residual(p, R, rho);
    }

    /// The law's cases in their order of trial.
    static constexpr std::array<LocalCase, 4> cases{{
        {true, Mode::stick, Mode::stick},
        {false, Mode::stick, Mode::stick},
        {false, Mode::positive, Mode::stick},
        {false, Mode::negative, Mode::stick},
    }};

    /// Exact solution of the 2×2 local problem with μ = p.mu (closed forms of
    /// each case; W row-major, W[1] = W_nt, W[2] = W_tn).
    // always inlined into the NLGS sweep (GCC 12 otherwise calls it: 15 % of a step)
    [[nodiscard, gnu::always_inline]] static LocalVector<2> solve(const LocalProblem<2>& p) {
        const double bn = p.b[0], bt = p.b[1];
        if (bn >= 0.0) {  // open
            return {0.0, 0.0};
        }
        const double Wnn = p.W[0], Wnt = p.W[1], Wtn = p.W[2], Wtt = p.W[3], mu = p.mu;
        const double eps_r = local_case_tolerance * (-bn / Wnn);
        const double eps_u = local_case_tolerance * std::max(-bn, std::abs(bt));
        const double det = Wnn * Wtt - Wnt * Wtn;
        // stick: W R = −b (skipped when W is singular to round-off)
        if (std::abs(det) > local_case_tolerance * Wnn * Wtt) {
            const double rn = (-bn * Wtt + bt * Wnt) / det;
            const double rt = (-bt * Wnn + bn * Wtn) / det;
            if (rn >= -eps_r && std::abs(rt) <= mu * rn + eps_r) {
                return {rn, rt};
            }
        }
        // slide+: r_t = −μ r_n, ũ_n = 0
        const double dp = Wnn - mu * Wnt;
        if (dp > 0.0) {
            const double r = -bn / dp;
            if (bt + (Wtn - mu * Wtt) * r >= -eps_u) {
                return {r, -mu * r};
            }
        }
        // slide−: r_t = +μ r_n
        const double dm = Wnn + mu * Wnt;
        if (dm > 0.0) {
            const double r = -bn / dm;
            if (bt + (Wtn + mu * Wtt) * r <= eps_u) {
                return {r, mu * r};
            }
        }
        return solve_at_case_boundary(p);
    }

    /// Round-off at a case boundary: the general case machinery, kept out of
    /// line so that the closed forms above stay lean (the NLGS's hot path).
    [[gnu::cold, gnu::noinline]] static LocalVector<2> solve_at_case_boundary(const LocalProblem<2>& p) {
        return solve_by_fixed_cases<2, cases[1], cases[2], cases[3]>(p);
    }

    /// |R − Π_K(R − ρ Ũ)|² with Ũ = (ũ_n + μ|u_t|, u_t) (De Saxcé's modified velocity).
    [[nodiscard]] static double natural_map_residual(const LocalProblem<2>& p, const LocalVector<2>& R,
                                                     double rho) {
        return natural_map_residual(R, local_velocity(p, R), p.mu, rho);
    }
    /// The same from the local velocity U (for problems assembled globally, as
    /// Siconos's fc2d_compute_error does with ρ = 1).
    [[nodiscard]] static double natural_map_residual(const LocalVector<2>& R, const LocalVector<2>& U, double mu,
                                                     double rho) {
        const std::array<double, 2> y{R[0] - rho * (U[0] + mu * std::abs(U[1])), R[1] - rho * U[1]};
        const auto q = project_on_friction_cone(y, mu);
        const double e0 = R[0] - q[0], e1 = R[1] - q[1];
        return e0 * e0 + e1 * e1;
    }
};

static_assert(ContactLaw<Coulomb>);

}  // namespace gouge
