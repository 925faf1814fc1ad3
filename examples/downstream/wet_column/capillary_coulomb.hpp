#pragma once
// A contact law written outside gouge: Coulomb friction with a capillary
// cohesion f_c that acts up to a rupture distance δ. It simplifies the liquid
// bridge of Richefeu, El Youssoufi & Radjai (Phys. Rev. E 73, 051304, 2006),
// whose force falls off exponentially with the gap from its value at contact,
// to that contact value held constant up to δ; in the cohesive
// Signorini–Coulomb form of contact dynamics (Jean, CMAME 177, 1999, Sect. 6).
// 2 unknowns per contact. A contact whose gap is at most δ when its row is
// built holds a bridge: it resists (or, apart, exerts) a tensile impulse up to
// c = f_c h, and friction acts on the total normal impulse:
//   r_n + c ≥ 0, ũ_n ≥ 0, (r_n + c) ũ_n = 0;
//   |r_t| ≤ μ (r_n + c), u_t = 0 if |r_t| < μ (r_n + c), else r_t = −μ (r_n + c) sign(u_t).
// Beyond δ the bridge is broken (c = 0): plain Coulomb. δ = 0 is the cohesion
// of touching contacts only.
//
// Exact local solve by a change of unknowns: with R' = R + c e_n,
// U = b + W R = (b − c W e_n) + W R', and R' solves gouge's Coulomb problem
// with b' = b − c W e_n; then R = R' − c e_n.
//
// Nothing here edits gouge: the law satisfies gouge::ContactLaw and plugs into
// gouge::MoreauJean as its pair or wall law.
#include <cmath>

#include <gouge/core/error.hpp>
#include <gouge/law/concepts.hpp>
#include <gouge/law/coulomb.hpp>
#include <gouge/law/local_problem.hpp>

namespace wet {

/// Coulomb friction μ_s with a capillary force f_c up to the gap δ.
struct CapillaryCoulomb {
    static constexpr int dofs = 2;  ///< (r_n, r_t)
    double mu_s = 0.4;              ///< sliding friction coefficient
    double cohesion_force = 0.0;    ///< f_c: the bridge's tensile force
    double rupture_distance = 0.0;  ///< δ: the largest gap that holds a bridge

    CapillaryCoulomb(double mu, double cohesion, double rupture = 0.0)
        : mu_s(mu), cohesion_force(cohesion), rupture_distance(rupture) {
        gouge::require(mu >= 0.0 && std::isfinite(mu), "CapillaryCoulomb: the friction coefficient must be >= 0");
        gouge::require(cohesion >= 0.0 && std::isfinite(cohesion), "CapillaryCoulomb: the cohesion force must be >= 0");
        gouge::require(rupture >= 0.0 && std::isfinite(rupture), "CapillaryCoulomb: the rupture distance must be >= 0");
    }

    /// What each contact of this law carries.
    struct Parameters {
        double mu = 0.0;        ///< μ_s
        double cohesion = 0.0;  ///< c = f_c h with a bridge, 0 without
    };
    /// A contact's, from its geometry when its row is built (gouge calls this).
    [[nodiscard]] Parameters parameters(const gouge::ContactGeometry& g, double h) const {
        return {mu_s, g.gap <= rupture_distance ? cohesion_force * h : 0.0};
    }

    /// The Coulomb problem of R' = R + c e_n.
    [[nodiscard]] static gouge::LocalProblem<2> shifted(gouge::LocalProblem<2> p, const Parameters& k) {
        p.b[0] -= k.cohesion * p.W[0];
        p.b[1] -= k.cohesion * p.W[2];  // W[2] = W_tn
        p.mu = k.mu;
        return p;
    }
    /// The exact local solve (gouge's NLGS calls this per contact and sweep).
    [[nodiscard]] static gouge::LocalVector<2> solve(const gouge::LocalProblem<2>& p, const Parameters& k) {
        gouge::LocalVector<2> R = gouge::Coulomb::solve(shifted(p, k));
        R[0] -= k.cohesion;
        return R;
    }
    /// The natural-map residual: Coulomb's, of R' = R + c e_n in the shifted problem.
    [[nodiscard]] static double natural_map_residual(const gouge::LocalProblem<2>& p, const Parameters& k,
                                                     const gouge::LocalVector<2>& R, double rho) {
        return gouge::Coulomb::natural_map_residual(shifted(p, k), gouge::LocalVector<2>{R[0] + k.cohesion, R[1]},
                                                    rho);
    }
};

static_assert(gouge::ContactLaw<CapillaryCoulomb>);

}  // namespace wet
