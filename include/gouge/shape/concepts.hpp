#pragma once
// What the solver needs of a shape (docs/architecture.md, "Policies").
#include <concepts>

namespace gouge {

/// A rigid 2D shape: its area, its moment of inertia per unit mass about the
/// centroid, and the radius of a circle about the centroid that contains it.
template <class S>
concept Shape = std::copyable<S> && requires(const S& s) {
    { s.area() } -> std::convertible_to<double>;
    { s.inertia_per_mass() } -> std::convertible_to<double>;
    { s.bounding_radius() } -> std::convertible_to<double>;
};

}  // namespace gouge
