#pragma once
// The rough-wall law of the study's cell (docs/method.md, "The shear cell"): a particle touching
// a wall can neither slide nor roll on it. Unilateral in the normal direction,
// and while r_n > 0 the tangential and rotational velocities are zero with
// unbounded r_t and m (Coulomb and rolling friction with μ_s = μ_r = ∞).
// 3 unknowns, R = (r_n, r_t, m), U = (ũ_n, u_t, w).
// Cases, in order: open (R = 0, ũ_n ≥ 0); stuck (U = 0, r_n ≥ 0). When the
// normal row is coupled to the others (an off-centre contact of a polygon)
// neither may hold; then the rolling friction cases with μ_s = μ_r =
// `fallback_coefficient` decide.
#include <cmath>
#include <limits>

#include "gouge/law/concepts.hpp"
#include "gouge/law/local_problem.hpp"
#include "gouge/law/rolling_friction.hpp"

namespace gouge {

/// Contacts that stick and lock whenever they press (rough walls).
struct RoughWall {
    static constexpr int dofs = 3;                       ///< (r_n, r_t, m)
    static constexpr double fallback_coefficient = 1e3;  ///< μ_s = μ_r when neither case holds

    /// Nothing: the coefficients are unbounded at every contact.
    struct Parameters {};
    [[nodiscard]] Parameters parameters(const ContactGeometry& /*g*/, double /*h*/) const { return {}; }

    /// The solver's entry (no parameters).
    [[nodiscard]] static LocalVector<3> solve(const LocalProblem<3>& p, const Parameters&) { return solve(p); }
    /// The natural-map residual (no parameters).
    [[nodiscard]] static double natural_map_residual(const LocalProblem<3>& p, const Parameters&, const LocalVector<3>& R,
                                                     double rho) {
        return natural_map_residual(p, R, rho);
    }

    /// Exact local solution.
    [[nodiscard]] static LocalVector<3> solve(const LocalProblem<3>& p) {
        if (p.b[0] >= 0.0) {
            return {0.0, 0.0, 0.0};
        }
        LocalVector<3> R{};
        constexpr LocalCase stuck{false, Mode::stick, Mode::stick};
        if (solve_fixed_case<3, stuck>(p, R) && R[0] >= 0.0) {
            return R;
        }
        LocalProblem<3> finite = p;
        finite.mu = fallback_coefficient;
        finite.roll_limit = fallback_coefficient;
        constexpr auto& c = RollingFriction::cases;
        return solve_by_fixed_cases<3, c[1], c[2], c[3], c[4], c[5], c[6], c[7], c[8], c[9]>(finite);
    }

    /// Residual of the law: the natural map of the normal part,
    /// r_n − max(0, r_n − ρ ũ_n), and, while pressing, ρ u_t and ρ w
    /// (they must vanish); while open, r_t and m (they must vanish).
    [[nodiscard]] static double natural_map_residual(const LocalProblem<3>& p, const LocalVector<3>& R, double rho) {
        const auto U = local_velocity(p, R);
        const double en = R[0] - std::max(0.0, R[0] - rho * U[0]);
        const double et = R[0] > 0.0 ? rho * U[1] : R[1];
        const double ew = R[0] > 0.0 ? rho * U[2] : R[2];
        return en * en + et * et + ew * ew;
    }
};

static_assert(ContactLaw<RoughWall>);

}  // namespace gouge
