#pragma once
// A step of a gouge scene as a Siconos 2D frictional contact problem
// (solver/fc2d_problem.hpp; io/fc2d_problem.hpp writes it), so that Siconos's solvers and gouge's fc2d solvers
// can solve the very problem gouge's NLGS solved.
//
// The problem is that of the particle–particle contacts (Signorini–Coulomb,
// two unknowns each): with H_α = the rows of contact α's local velocity in the
// body velocities (u_n = n·(v_i − v_j) + (r_i×n) ω_i − (r_j×n) ω_j, u_t
// likewise along t) and M⁻¹ the bodies' inverse masses,
//   W_αβ = Σ_b H_α,b M_b⁻¹ H_β,bᵀ  (b a body of both α and β),
//   q_α  = u_α at the step's velocities with the pair impulses taken out,
// gap term included. The wall contacts (a law with a rolling unknown, outside
// fc2d's scope) keep their impulses: they are part of q. So u = W R + q
// holds exactly at gouge's impulses R, and the natural-map error of R in this
// problem is the error of gouge's pair solution.
#include <type_traits>
#include <span>
#include <vector>

#include <Eigen/Sparse>

#include "gouge/core/error.hpp"
#include "gouge/law/coulomb.hpp"
#include "gouge/solver/fc2d_problem.hpp"
#include "gouge/solver/contact_group.hpp"
#include "gouge/solver/nlgs.hpp"

namespace gouge {

/// The fc2d problem of the contacts `pairs` (a two-unknown law) at the
/// velocities `motion` that include their impulses.
template <ContactLaw L>
Fc2dProblem fc2d_problem_of(const ContactGroup<L>& pairs, std::span<const BodyMotion> motion) {
    static_assert(std::is_same_v<L, Coulomb>,
                  "fc2d_problem_of: an fc2d problem holds Coulomb's contacts (two unknowns and mu, nothing else)");
    const int nc = static_cast<int>(pairs.size());
    Fc2dProblem p;
    p.contacts = nc;
    p.storage = 1;
    p.q.resize(2 * nc);
    p.mu.resize(nc);
    // the velocities without the pair impulses
    std::vector<BodyMotion> free(motion.begin(), motion.end());
    for (const auto& r : pairs.rows) {
        const LocalVector<2> minus{-r.R[0], -r.R[1]};
        detail::apply_impulse(r, minus, free[r.i], free[r.j]);
    }
    // the contacts of each body, for the off-diagonal blocks
    std::vector<std::vector<int>> of_body(motion.size());
    for (int a = 0; a < nc; ++a) {
        of_body[pairs.rows[a].i].push_back(a);
        of_body[pairs.rows[a].j].push_back(a);
    }
    // H_α,b: 2 × 3 rows (x, y, ω) of contact α for body b (sign −1 for its second body)
    auto rows_of = [&](int a, std::uint32_t b, double h[2][3]) {
        const auto& r = pairs.rows[a];
        const double s = (b == r.i) ? 1.0 : -1.0;
        const double cn = (b == r.i) ? r.cross_n_i : r.cross_n_j, ct = (b == r.i) ? r.cross_t_i : r.cross_t_j;
        h[0][0] = s * r.nx, h[0][1] = s * r.ny, h[0][2] = s * cn;
        h[1][0] = -s * r.ny, h[1][1] = s * r.nx, h[1][2] = s * ct;
    };
    std::vector<Eigen::Triplet<double>> t;
    for (int a = 0; a < nc; ++a) {
        const auto& r = pairs.rows[a];
        const auto U = detail::current_local_velocity(r, free[r.i], free[r.j]);
        p.q[2 * a] = U[0];
        p.q[2 * a + 1] = U[1];
        p.mu[a] = r.law.mu;
        for (std::uint32_t b : {r.i, r.j}) {
            const BodyMotion& m = motion[b];
            if (m.inv_mass_x == 0.0 && m.inv_mass_y == 0.0 && m.inv_inertia == 0.0) continue;  // a fixed body couples nothing
            double ha[2][3];
            rows_of(a, b, ha);
            for (int c : of_body[b]) {
                double hc[2][3];
                rows_of(c, b, hc);
                for (int x = 0; x < 2; ++x)
                    for (int y = 0; y < 2; ++y) {
                        const double w = ha[x][0] * m.inv_mass_x * hc[y][0] + ha[x][1] * m.inv_mass_y * hc[y][1] + ha[x][2] * m.inv_inertia * hc[y][2];
                        if (w != 0.0) t.emplace_back(2 * a + x, 2 * c + y, w);
                    }
            }
        }
    }
    p.W.resize(2 * nc, 2 * nc);
    p.W.setFromTriplets(t.begin(), t.end());  // duplicates (two bodies shared) are summed
    return p;
}

/// gouge's impulses of `pairs` as an fc2d vector r (r_n, r_t per contact).
template <ContactLaw L>
Eigen::VectorXd fc2d_impulses_of(const ContactGroup<L>& pairs) {
    Eigen::VectorXd r(2 * static_cast<Eigen::Index>(pairs.size()));
    for (std::size_t a = 0; a < pairs.size(); ++a) {
        r[2 * static_cast<Eigen::Index>(a)] = pairs.rows[a].R[0];
        r[2 * static_cast<Eigen::Index>(a) + 1] = pairs.rows[a].R[1];
    }
    return r;
}

}  // namespace gouge
