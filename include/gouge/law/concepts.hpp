#pragma once
// What the NSCD solver needs of a contact law (docs/architecture.md, "Policies").
#include <concepts>
#include <type_traits>

#include "gouge/law/local_problem.hpp"

namespace gouge {

/// A contact law: its number of unknowns per contact (2 or 3); the parameter
/// block its contacts carry (`Parameters`: its coefficients at one contact,
/// which the solver stores in each row and hands back without reading), made
/// by `parameters(geometry, h)` (law/local_problem.hpp's ContactGeometry) when a contact's row is built (h: the time
/// step, for laws with a force threshold); its exact local solve of
/// U = b + W R (law/local_problem.hpp's W and b) with those parameters; and its
/// natural-map residual. A new law is a new type: the solver needs no edit.
template <class L>
concept ContactLaw = requires(const L& law, const LocalProblem<L::dofs>& p, const typename L::Parameters& k,
                              const LocalVector<L::dofs>& R, const ContactGeometry& g, double h) {
    requires L::dofs == 2 || L::dofs == 3;
    requires std::is_trivially_copyable_v<typename L::Parameters>;
    { law.parameters(g, h) } -> std::same_as<typename L::Parameters>;
    { L::solve(p, k) } -> std::same_as<LocalVector<L::dofs>>;
    { L::natural_map_residual(p, k, R, 1.0) } -> std::convertible_to<double>;
};

}  // namespace gouge
