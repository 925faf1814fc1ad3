#pragma once
// Coulomb friction with a tensile cohesion threshold (the cohesive
// Signorini–Coulomb law of contact dynamics: Jean 1999, Sect. 6; Radjai &
// Richefeu, Mech. Mater. 41, 2009, Sect. 3.3), 2 unknowns per contact. A
// touching contact (gap ≤ 0 when its row is built) resists a tensile impulse
// up to c = f_c h, f_c the cohesion force; friction acts on the shifted
// normal impulse:
//   r_n + c ≥ 0, ũ_n ≥ 0, (r_n + c) ũ_n = 0;
//   |r_t| ≤ μ (r_n + c), u_t = 0 if |r_t| < μ (r_n + c), else r_t = −μ (r_n + c) sign(u_t).
// A contact within the alert distance but not touching has c = 0 (no
// attraction at a distance): plain Coulomb.
//
// Exact local solve by a change of unknowns: with R' = R + c e_n,
// U = b + W R = (b − c W e_n) + W R', and R' solves the Coulomb problem with
// b' = b − c W e_n; then R = R' − c e_n. This law is here to show that a law
// with a coefficient of its own plugs into the solver without an edit to it.
#include <cmath>

#include "gouge/core/error.hpp"
#include "gouge/law/concepts.hpp"
#include "gouge/law/coulomb.hpp"
#include "gouge/law/local_problem.hpp"

namespace gouge {

/// Coulomb friction μ_s with a cohesion force f_c at touching contacts.
struct CohesiveCoulomb {
    static constexpr int dofs = 2;  ///< (r_n, r_t)
    double mu_s = 0.4;              ///< sliding friction coefficient
    double cohesion_force = 0.0;    ///< f_c: the largest tensile normal force of a touching contact

    CohesiveCoulomb(double mu, double cohesion) : mu_s(mu), cohesion_force(cohesion) {
        require(mu >= 0.0 && std::isfinite(mu), "CohesiveCoulomb: the friction coefficient must be >= 0");
        require(cohesion >= 0.0 && std::isfinite(cohesion), "CohesiveCoulomb: the cohesion force must be >= 0");
    }

    /// What each contact of this law carries.
    struct Parameters {
        double mu = 0.0;        ///< μ_s
        double cohesion = 0.0;  ///< c = f_c h at a touching contact, 0 at one that is not
    };
    /// A contact's, from its geometry when its row is built.
    [[nodiscard]] Parameters parameters(const ContactGeometry& g, double h) const {
        return {mu_s, g.gap <= 0.0 ? cohesion_force * h : 0.0};
    }

    /// The Coulomb problem of R' = R + c e_n.
    [[nodiscard]] static LocalProblem<2> shifted(LocalProblem<2> p, const Parameters& k) {
        p.b[0] -= k.cohesion * p.W[0];
        p.b[1] -= k.cohesion * p.W[2];  // W[2] = W_tn
        p.mu = k.mu;
        return p;
    }
    /// The exact local solve.
    [[nodiscard, gnu::always_inline]] static LocalVector<2> solve(const LocalProblem<2>& p, const Parameters& k) {
        LocalVector<2> R = Coulomb::solve(shifted(p, k));
        R[0] -= k.cohesion;
        return R;
    }
    /// The natural-map residual: Coulomb's, of R' = R + c e_n in the shifted problem.
    [[nodiscard]] static double natural_map_residual(const LocalProblem<2>& p, const Parameters& k,
                                                     const LocalVector<2>& R, double rho) {
        return Coulomb::natural_map_residual(shifted(p, k), LocalVector<2>{R[0] + k.cohesion, R[1]}, rho);
    }
};

static_assert(ContactLaw<CohesiveCoulomb>);

}  // namespace gouge
