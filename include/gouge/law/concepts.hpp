#pragma once
// What the NSCD solver needs of a contact law (docs/architecture.md, "Policies").
#include <concepts>

#include "gouge/law/local_problem.hpp"

namespace gouge {

/// A contact law: its number of unknowns per contact (2 or 3), the per-contact
/// coefficients it sets from a contact's rolling arm, its exact local solve
/// and its natural-map residual.
template <class L>
concept ContactLaw = requires(const L& law, const LocalProblem<L::dofs>& p, const LocalVector<L::dofs>& R,
                              double rolling_arm) {
    requires L::dofs == 2 || L::dofs == 3;
    { law.sliding_coefficient() } -> std::convertible_to<double>;
    { law.roll_limit(rolling_arm) } -> std::convertible_to<double>;
    { L::solve(p) } -> std::same_as<LocalVector<L::dofs>>;
    { L::natural_map_residual(p, R, 1.0) } -> std::convertible_to<double>;
};

}  // namespace gouge
