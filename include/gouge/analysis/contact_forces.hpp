#pragma once
// The contact forces of a packing as the analysis sees them: one entry per
// interacting pair (a side–side polygon contact counts once, with the
// resultant of its two points; docs/method.md, "What is measured"), with the pair's unit normal
// and the normal and tangential components of the force f = R / h on body i.
#include <cstdint>
#include <vector>

#include "gouge/core/types.hpp"
#include "gouge/solver/contact_group.hpp"

namespace gouge {

/// The force one pair of particles transmits.
struct PairForce {
    std::uint32_t i = 0, j = 0;  ///< bodies (force on i; n points from j to i)
    Vec2 normal{0.0, 1.0};       ///< unit normal
    double fn = 0.0;             ///< normal force (> 0 in compression)
    double ft = 0.0;             ///< tangential force along t = (−n_y, n_x)
    Vec2 branch{0.0, 0.0};       ///< ℓ: centre of j to centre of i (minimum image)
};

/// Pair forces of a contact group, impulses divided by the time step h: one
/// per manifold (the sum over its points, in the frame of its first point:
/// the points of a side–side pair share the reference side's normal), in the
/// manifolds' order whatever the rows' order. Only
/// force-bearing pairs (f_n > 0).
template <ContactLaw L>
std::vector<PairForce> pair_forces(const ContactGroup<L>& pairs, double h) {
    std::vector<PairForce> out;
    out.reserve(pairs.manifolds.size());
    for (const ContactManifold& m : pairs.manifolds) {
        const ContactFrame& f = m.point[0];
        out.push_back({f.i, f.j, f.normal, 0.0, 0.0, f.branch});
    }
    for (std::size_t c = 0; c < pairs.size(); ++c) {
        PairForce& p = out[pairs.manifold[c]];
        const auto& r = pairs.rows[c];
        if (r.nx == p.normal.x() && r.ny == p.normal.y()) {
            p.fn += r.R[0] / h;
            p.ft += r.R[1] / h;
        } else {  // a point with a normal of its own (a separated polygon pair's second point): its force in the first's frame
            const Vec2 n(r.nx, r.ny), f = r.R[0] * n + r.R[1] * perp(n);
            p.fn += f.dot(p.normal) / h;
            p.ft += f.dot(perp(p.normal)) / h;
        }
    }
    std::erase_if(out, [](const PairForce& f) { return !(f.fn > 0.0); });
    return out;
}

}  // namespace gouge
