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
/// per manifold (the sum over its points, which share the normal of the
/// reference side), in the manifolds' order whatever the rows' order. Only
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
        p.fn += pairs.rows[c].R[0] / h;
        p.ft += pairs.rows[c].R[1] / h;
    }
    std::erase_if(out, [](const PairForce& f) { return !(f.fn > 0.0); });
    return out;
}

}  // namespace gouge
