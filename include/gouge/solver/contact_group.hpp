#pragma once
// The contacts of one law: per contact point a row, its frame reduced to what
// the NLGS needs (normal, lever-arm cross products, Delassus block, gap term,
// coefficients, impulses), plus cold data (branch vectors, gaps, keys, the
// row's manifold) and the manifolds themselves, one per touching pair. Built
// from the narrow phase's manifolds once per step; warm-started from the
// previous step's impulses of persistent contacts (same key). The rows may be
// put in any order (permute): what is counted per pair reads the manifolds.
#include <algorithm>
#include <cstdint>
#include <span>
#include <type_traits>
#include <utility>
#include <vector>

#include "gouge/collide/contact_manifold.hpp"
#include "gouge/core/error.hpp"
#include "gouge/law/concepts.hpp"
#include "gouge/solver/system.hpp"

namespace gouge {

/// The NLGS's per-contact working set for a law with D unknowns whose
/// contacts carry the parameter block P (the law's Parameters: its
/// coefficients at this contact, e.g. μ_s, or μ_s and μ_r |ℓ|).
template <int D, class P>
struct ContactRow {
    std::uint32_t i = 0, j = 0;   ///< bodies
    std::uint16_t skip_left = 0;    ///< rebuilds of the active rows this open contact still sits out (nlgs.hpp)
    std::uint16_t skip_period = 0;  ///< the length of its last such run, doubled while it stays open
    double nx = 0.0, ny = 1.0;    ///< normal (tangent t = (−n_y, n_x))
    double cross_n_i = 0.0, cross_t_i = 0.0;  ///< r_i × n, r_i × t
    double cross_n_j = 0.0, cross_t_j = 0.0;  ///< r_j × n, r_j × t
    double bias = 0.0;            ///< gap term added to u_n: max(g, 0)/h (or g/h)
    P law{};                      ///< the law's parameters at this contact
    LocalMatrix<D> W{};           ///< Delassus block
    LocalVector<D> R{};           ///< impulses (r_n, r_t[, m])
};

/// The force of a row's impulses on body i, f = (r_n n + r_t t) / h with
/// t = (−n_y, n_x), in the global frame (−f on body j).
template <int D, class P>
[[nodiscard]] Vec2 contact_force(const ContactRow<D, P>& r, double h) {
    return Vec2{(r.nx * r.R[0] - r.ny * r.R[1]) / h, (r.ny * r.R[0] + r.nx * r.R[1]) / h};
}

/// Stable identity of a contact across steps: bodies and feature.
[[nodiscard]] inline std::uint64_t contact_key(std::uint32_t i, std::uint32_t j, std::uint32_t feature) {
    return (static_cast<std::uint64_t>(i) << 40) | (static_cast<std::uint64_t>(j) << 16) |
           static_cast<std::uint64_t>(feature & 0xffffu);
}

/// The row type of the contacts of law L.
template <ContactLaw L>
using RowOf = ContactRow<L::dofs, typename L::Parameters>;

/// Contacts governed by the law L.
template <ContactLaw L>
struct ContactGroup {
    using law_type = L;                      ///< the contact law
    static constexpr int dofs = L::dofs;     ///< unknowns per contact
    std::vector<RowOf<L>> rows;              ///< hot data, in sweep order
    std::vector<Vec2> branch;                ///< per row: branch vector ℓ
    std::vector<double> gap;                 ///< per row: gap at the predicted configuration
    std::vector<std::uint64_t> key;          ///< per row: contact identity
    std::vector<std::uint32_t> manifold;     ///< per row: index of its manifold
    std::vector<ContactManifold> manifolds;  ///< the touching pairs, as the narrow phase found them

    /// Number of contact points (rows).
    [[nodiscard]] std::size_t size() const { return rows.size(); }
    /// Removes every contact.
    void clear() {
        clear_rows();
        manifolds.clear();
    }

    /// The rows of every manifold, in the manifolds' order, under `law`; `h`
    /// the time step; the gap term is g/h for a gap g ≥ 0 and β g/h for an
    /// overlap, β = `overlap_correction` (0: max(g, 0)/h, overlaps are left
    /// alone; 1: g/h, they are removed in one step; in between, a fraction β
    /// per step, as Baumgarte's stabilisation does).
    void build_rows(const L& law, const std::vector<BodyMotion>& motion, double h, double overlap_correction) {
        clear_rows();
        for (std::size_t id = 0; id < manifolds.size(); ++id) {
            const ContactManifold& m = manifolds[id];
            for (int k = 0; k < m.count; ++k) {
                add_row(m.point[k], law, motion, h, overlap_correction);
                manifold.push_back(static_cast<std::uint32_t>(id));
            }
        }
    }

    /// Appends the contacts of `other` (its manifolds after this group's).
    void append(const ContactGroup& other) {
        const auto offset = static_cast<std::uint32_t>(manifolds.size());
        rows.insert(rows.end(), other.rows.begin(), other.rows.end());
        branch.insert(branch.end(), other.branch.begin(), other.branch.end());
        gap.insert(gap.end(), other.gap.begin(), other.gap.end());
        key.insert(key.end(), other.key.begin(), other.key.end());
        for (std::uint32_t m : other.manifold) manifold.push_back(m + offset);
        manifolds.insert(manifolds.end(), other.manifolds.begin(), other.manifolds.end());
    }

    /// Puts the rows in the order `order` (row k becomes the old row
    /// order[k]), with their cold data; the manifolds stay as they are.
    void permute(std::span<const std::uint32_t> order) {
        require(order.size() == rows.size(), "contacts: a permutation must name every row once");
        std::vector<char> seen(rows.size(), 0);
        for (std::uint32_t c : order) {
            require(c < rows.size() && !seen[c], "contacts: a permutation must name every row once");
            seen[c] = 1;
        }
        auto reorder = [&](auto& v) {
            std::remove_cvref_t<decltype(v)> out;
            out.reserve(v.size());
            for (std::uint32_t c : order) out.push_back(v[c]);
            v = std::move(out);
        };
        reorder(rows);
        reorder(branch);
        reorder(gap);
        reorder(key);
        reorder(manifold);
    }


    /// The impulses by contact key, sorted by key: all the next step's warm
    /// start needs of this one (24 or 32 bytes a contact, not the row's 128+).
    using Impulses = std::vector<std::pair<std::uint64_t, LocalVector<L::dofs>>>;
    void impulses_by_key(Impulses& out) const {
        out.resize(rows.size());
        for (std::size_t c = 0; c < rows.size(); ++c) out[c] = {key[c], rows[c].R};
        std::sort(out.begin(), out.end());  // keys are unique; ties would be ordered by R: deterministic
    }

    /// Sets the impulses of contacts present in `previous` (same key) to their
    /// values there; the others start at zero. Returns how many were found.
    std::size_t warm_start_from(const Impulses& previous) {
        std::size_t found = 0;
        for (std::size_t c = 0; c < rows.size(); ++c) {
            auto it = std::lower_bound(previous.begin(), previous.end(), key[c],
                                       [](const auto& e, std::uint64_t k) { return e.first < k; });
            if (it != previous.end() && it->first == key[c]) {
                rows[c].R = it->second;
                ++found;
            }
        }
        return found;
    }

private:
    // the rows and their cold data, not the manifolds
    void clear_rows() {
        rows.clear();
        branch.clear();
        gap.clear();
        key.clear();
        manifold.clear();
    }
    void add_row(const ContactFrame& f, const L& law, const std::vector<BodyMotion>& motion, double h,
                 double overlap_correction) {
        RowOf<L> r;
        r.i = f.i;
        r.j = f.j;
        r.nx = f.normal.x();
        r.ny = f.normal.y();
        const Vec2 t = perp(f.normal);
        r.cross_n_i = cross(f.lever_i, f.normal);
        r.cross_t_i = cross(f.lever_i, t);
        r.cross_n_j = cross(f.lever_j, f.normal);
        r.cross_t_j = cross(f.lever_j, t);
        r.bias = (f.gap >= 0.0 ? f.gap : overlap_correction * f.gap) / h;
        r.law = law.parameters(ContactGeometry{f.gap, f.rolling_arm}, h);
        const BodyMotion& a = motion[f.i];
        const BodyMotion& b = motion[f.j];
        // W = G_i M_i⁻¹ G_iᵀ + G_j M_j⁻¹ G_jᵀ, rows of G: (n, r×n), (t, r×t), (0, 0, 1)
        const double gx[3] = {r.nx, t.x(), 0.0}, gy[3] = {r.ny, t.y(), 0.0};
        const double gi[3] = {r.cross_n_i, r.cross_t_i, 1.0}, gj[3] = {r.cross_n_j, r.cross_t_j, 1.0};
        // exactly symmetric: the upper triangle, mirrored
        for (int p = 0; p < L::dofs; ++p)
            for (int q = p; q < L::dofs; ++q)
                r.W[p * L::dofs + q] = r.W[q * L::dofs + p] =
                    (a.inv_mass_x + b.inv_mass_x) * gx[p] * gx[q] + (a.inv_mass_y + b.inv_mass_y) * gy[p] * gy[q] +
                    a.inv_inertia * gi[p] * gi[q] + b.inv_inertia * gj[p] * gj[q];
        rows.push_back(r);
        branch.push_back(f.branch);
        gap.push_back(f.gap);
        key.push_back(contact_key(f.i, f.j, f.feature));
    }
};

}  // namespace gouge
