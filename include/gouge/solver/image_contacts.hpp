#pragma once
// Contacts across the sliding boundary of a Lees–Edwards cell
// (core/lees_edwards.hpp). Body j of such a row is seen through its image in
// the row above, which moves at v_j + (V, Ḣ): the row's relative velocity is
//   u = G_i v_i − G_j v_j − G_j^trans (V, Ḣ),
// so the height's velocity enters as a third body with the translational
// part of j's Jacobian. Its impulse is that of j: the height is loaded by the
// normal forces across the boundary (its inverse mass adds to W), which is
// what holds σ_yy at σ_n (docs/method.md). The rows themselves are ordinary
// ContactRows in a ContactGroup (the analysis reads them like any pair);
// ImageContacts tells the NLGS which body is the height.
#include <span>
#include <type_traits>

#include "gouge/solver/nlgs.hpp"

namespace gouge {

/// A group of rows across the sliding boundary and the body of the cell's height.
template <ContactLaw L>
struct ImageContacts {
    using law_type = L;      ///< the contact law
    ContactGroup<L>& group;  ///< rows whose body j is seen through its image above
    std::uint32_t height;    ///< the height's body in the motion array
    /// Number of contacts.
    [[nodiscard]] std::size_t size() const { return group.size(); }
};

/// Adds the height's inverse mass to the Delassus block of an image row:
/// W += M_h⁻¹ G_j^trans G_j^transᵀ.
template <int D, class P>
void add_height_mass(ContactRow<D, P>& r, const BodyMotion& height) {
    const double gx[3] = {r.nx, -r.ny, 0.0}, gy[3] = {r.ny, r.nx, 0.0};
    for (int p = 0; p < D; ++p)
        for (int q = p; q < D; ++q) {  // the upper triangle, mirrored: W stays exactly symmetric
            r.W[p * D + q] += height.inv_mass_x * gx[p] * gx[q] + height.inv_mass_y * gy[p] * gy[q];
            r.W[q * D + p] = r.W[p * D + q];
        }
}

namespace detail {
// j's image: its velocity plus the height's (V, Ḣ).
inline BodyMotion image_of(const BodyMotion& b, const BodyMotion& height) {
    BodyMotion m = b;
    m.vx += height.vx;
    m.vy += height.vy;
    return m;
}
// Pushes the impulse change dR of row r into i, j and the height.
template <int D, class P>
inline void apply_image_impulse(const ContactRow<D, P>& r, const std::type_identity_t<LocalVector<D>>& dR, BodyMotion& a, BodyMotion& b,
                                BodyMotion& height) {
    apply_impulse(r, dR, a, b);
    height.vx -= height.inv_mass_x * (r.nx * dR[0] - r.ny * dR[1]);
    height.vy -= height.inv_mass_y * (r.ny * dR[0] + r.nx * dR[1]);
}
}  // namespace detail

/// The image rows (found by nlgs()'s conjugate gradient).
template <ContactLaw L>
std::vector<RowOf<L>>& rows_of(ImageContacts<L>& g) {
    return g.group.rows;
}
/// Pushes the impulse change dR of an image row into its bodies and the height.
template <ContactLaw L>
void push_impulse(const ImageContacts<L>& g, const RowOf<L>& r, const LocalVector<L::dofs>& dR,
                  std::span<BodyMotion> motion) {
    detail::apply_image_impulse(r, dR, motion[r.i], motion[r.j], motion[g.height]);
}

/// One Gauss–Seidel sweep over the image rows (found by nlgs()); they are
/// never skipped (few, and every one loads the height).
template <ContactLaw L, detail::RelaxationPolicy X, detail::SkippingPolicy Y = detail::NoSkipping>
void sweep(ImageContacts<L>& g, std::span<BodyMotion> motion, bool forward, detail::NormSums& sums, const X& relax,
           const Y& /*skip*/ = {}) {
    auto& rows = g.group.rows;
    const std::size_t n = rows.size();
    BodyMotion& h = motion[g.height];
    for (std::size_t k = 0; k < n; ++k) {
        auto& r = rows[forward ? k : n - 1 - k];
        BodyMotion& a = motion[r.i];
        BodyMotion& b = motion[r.j];
        const auto dR = detail::local_update<L>(r, a, detail::image_of(b, h), sums, relax);
        detail::apply_image_impulse(r, dR, a, b, h);
    }
    sums.count += n;
}

/// The image rows' share of the natural-map error (found by natural_map_error()).
template <ContactLaw L>
void add_natural_map_terms(std::span<const BodyMotion> motion, const ImageContacts<L>& g, double& err2,
                           double& norm2) {
    for (const auto& r : g.group.rows) {
        const auto p = detail::local_problem(r, motion[r.i], detail::image_of(motion[r.j], motion[g.height]));
        err2 += L::natural_map_residual(p, r.law, r.R, 1.0 / r.W[0]);
        for (double x : r.R) norm2 += x * x;
    }
}

/// Applies the image rows' current impulses (warm start).
template <ContactLaw L>
void apply_impulses(const ImageContacts<L>& g, std::span<BodyMotion> motion) {
    for (const auto& r : g.group.rows) detail::apply_image_impulse(r, r.R, motion[r.i], motion[r.j], motion[g.height]);
}

}  // namespace gouge
