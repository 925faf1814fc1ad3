#pragma once
// The contact forces of a packing as the analysis sees them: one entry per
// interacting pair (a side–side polygon contact counts once, with the
// resultant of its two points; physics.md §6), with the pair's unit normal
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

/// Pair forces of a contact group, impulses divided by the time step h. Points
/// of one pair are adjacent in the group, as the narrow phase emits them, and
/// share the normal of the reference side. Only force-bearing pairs (f_n > 0).
template <ContactLaw L>
std::vector<PairForce> pair_forces(const ContactGroup<L>& pairs, double h) {
    std::vector<PairForce> out;
    out.reserve(pairs.size());
    for (std::size_t c = 0; c < pairs.size(); ++c) {
        const auto& r = pairs.rows[c];
        if (c > 0 && pairs.rows[c - 1].i == r.i && pairs.rows[c - 1].j == r.j) {
            out.back().fn += r.R[0] / h;
            out.back().ft += r.R[1] / h;
            continue;
        }
        out.push_back({r.i, r.j, Vec2{r.nx, r.ny}, r.R[0] / h, r.R[1] / h, pairs.branch[c]});
    }
    std::erase_if(out, [](const PairForce& f) { return !(f.fn > 0.0); });
    return out;
}

}  // namespace gouge
