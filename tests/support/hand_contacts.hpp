#pragma once
// Hand-made contacts for the analysis tests: a manifold of one or more points
// with given impulses, appended to a contact group with its rows, as the
// narrow phase and the solver would have left them.
#include <initializer_list>

#include "gouge/solver/contact_group.hpp"

namespace gouge::test {

/// Appends the pair (i, j) with unit normal `normal` (from j to i) and branch
/// vector `branch`, one row per impulse of `R` (a side–side pair has two).
template <ContactLaw L>
void add_hand_pair(ContactGroup<L>& g, std::uint32_t i, std::uint32_t j, Vec2 normal, Vec2 branch,
                   std::initializer_list<LocalVector<L::dofs>> R) {
    ContactManifold m;
    const auto id = static_cast<std::uint32_t>(g.manifolds.size());
    for (const auto& r : R) {
        ContactFrame f;
        f.i = i;
        f.j = j;
        f.feature = static_cast<std::uint32_t>(m.count);
        f.normal = normal;
        f.branch = branch;
        RowOf<L> row;
        row.i = i;
        row.j = j;
        row.nx = normal.x();
        row.ny = normal.y();
        row.R = r;
        g.rows.push_back(row);
        g.branch.push_back(branch);
        g.gap.push_back(0.0);
        g.key.push_back(contact_key(i, j, f.feature));
        g.manifold.push_back(id);
        m.push(f);
    }
    g.manifolds.push_back(m);
}

}  // namespace gouge::test
