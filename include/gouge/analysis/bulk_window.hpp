#pragma once
// Measures of the bulk: the study's quantities in a horizontal band
// lo ≤ y < hi of the cell, away from the loose layers along rough walls
// (docs/method.md, "Bulk measures").
//
// * Stress: Love's average over the particles whose centre lies in the band
//   (Love 1927; Bagi, Mech. Mater. 22, 1996), with the band's own volume
//   V_b = L (hi − lo):  σ = −(1/V_b) Σ_{i in band} Σ_{c on i} f_c ⊗ r_c,
//   r_c the lever from the centre of i to the contact point and f_c the force
//   on i (compression positive). A contact between two particles of the band
//   thus adds f ⊗ ℓ, as in the whole-cell formula; one across the band's
//   edge adds its inside particle's term −f ⊗ r_i (half of f ⊗ ℓ between
//   equal disks). The antisymmetric part is exactly
//   the couples on the band's particles: V_b (σ_yx − σ_xy) = Σ_{i in band}
//   (Σ_c M_c − I_i ω̇_i), M_c the rolling couples.
// * Solid fraction: the area of the particles' parts inside the band
//   (Shape::area_between) over V_b.
// * Coordination: z = Σ_{i in band} c_i / N_b, c_i the force-bearing pair
//   contacts of particle i; without floating particles (the 2-core of the
//   whole cell's contact graph) both the particles and their contacts with
//   floating ones are left out.
// * Anisotropies and force PDF: the pairs whose branch vector's midpoint lies
//   in the band.
// A band covering the whole cell gives the whole-cell values.
#include <cmath>
#include <cstdint>
#include <vector>

#include "gouge/analysis/anisotropy.hpp"
#include "gouge/analysis/contact_forces.hpp"
#include "gouge/analysis/coordination.hpp"
#include "gouge/analysis/stress.hpp"
#include "gouge/solver/system.hpp"

namespace gouge {

/// A horizontal band lo ≤ y < hi; in a cell periodic in y with period
/// `period` (> 0), y is taken modulo the period first.
struct BulkWindow {
    double lo = 0.0, hi = 0.0;
    double period = 0.0;  ///< the cell's period in y (Lees–Edwards); 0: not periodic
    /// Whether height y lies in the band.
    [[nodiscard]] bool contains(double y) const {
        if (period > 0.0) y = lo + (y - lo) - period * std::floor((y - lo) / period);
        return y >= lo && y < hi;
    }
    /// hi − lo.
    [[nodiscard]] double height() const { return hi - lo; }
};

/// The lever r from the centre of body i (or j) to the contact point, from a
/// row's cross products: r × n and r × t give r = (r × t) n − (r × n) t.
template <int D, class P>
[[nodiscard]] Vec2 lever_i(const ContactRow<D, P>& r) {
    return Vec2{r.cross_t_i * r.nx + r.cross_n_i * r.ny, r.cross_t_i * r.ny - r.cross_n_i * r.nx};
}
template <int D, class P>
[[nodiscard]] Vec2 lever_j(const ContactRow<D, P>& r) {
    return Vec2{r.cross_t_j * r.nx + r.cross_n_j * r.ny, r.cross_t_j * r.ny - r.cross_n_j * r.nx};
}

namespace detail {
// −f ⊗ r added to s.
inline void add_love_term(Tensor2& s, double fx, double fy, const Vec2& r) {
    s.xx -= fx * r.x();
    s.xy -= fx * r.y();
    s.yx -= fy * r.x();
    s.yy -= fy * r.y();
}
}  // namespace detail

/// Which particles have their centre in the band (1) or not (0).
template <Shape S>
[[nodiscard]] std::vector<char> particles_in(const System<S>& sys, const BulkWindow& w) {
    std::vector<char> in(sys.particle_count());
    for (std::size_t i = 0; i < in.size(); ++i) in[i] = w.contains(sys.pose[i].x.y());
    return in;
}

/// Love's average stress over the particles marked in `inside`, volume `volume`;
/// `groups` are the contact groups (pairs and walls), forces = impulses / h.
template <ContactLaw... L>
[[nodiscard]] Tensor2 love_stress(const std::vector<char>& inside, double h, double volume,
                                  const ContactGroup<L>&... groups) {
    Tensor2 s;
    auto add = [&](const auto& g) {
        for (const auto& r : g.rows) {
            const Vec2 f = contact_force(r, h);
            if (r.i < inside.size() && inside[r.i]) detail::add_love_term(s, f.x(), f.y(), lever_i(r));
            if (r.j < inside.size() && inside[r.j]) detail::add_love_term(s, -f.x(), -f.y(), lever_j(r));
        }
    };
    (add(groups), ...);
    s.xx /= volume;
    s.xy /= volume;
    s.yx /= volume;
    s.yy /= volume;
    return s;
}

/// Area of the particles' parts inside the band over its area L (hi − lo).
template <Shape S>
[[nodiscard]] double solid_fraction_in(const System<S>& sys, const BulkWindow& w, double width) {
    double a = 0.0;
    for (std::size_t i = 0; i < sys.particle_count(); ++i) {
        a += sys.shape[i].area_between(sys.pose[i], w.lo, w.hi);
        if (w.period > 0.0)  // the parts of the images above and below
            for (const double k : {-1.0, 1.0}) {
                Pose image = sys.pose[i];
                image.x.y() += k * w.period;
                a += sys.shape[i].area_between(image, w.lo, w.hi);
            }
    }
    return a / (width * w.height());
}

/// Coordination of the particles marked in `inside`, given the force-bearing
/// pair edges and the floating particles of the whole cell.
[[nodiscard]] inline Coordination coordination_in(const std::vector<char>& inside, const std::vector<ContactEdge>& edges,
                                                  const std::vector<char>& floating) {
    Coordination z;
    double count = 0.0, backbone_count = 0.0, members = 0.0, backbone = 0.0;
    for (std::size_t i = 0; i < inside.size(); ++i)
        if (inside[i]) {
            members += 1.0;
            backbone += !floating[i];
        }
    for (const auto& [i, j] : edges) {
        const double both_kept = !floating[i] && !floating[j];
        if (inside[i]) count += 1.0, backbone_count += both_kept;
        if (inside[j]) count += 1.0, backbone_count += both_kept;
    }
    if (members == 0.0) return z;
    z.z = count / members;
    z.z_backbone = backbone > 0.0 ? backbone_count / backbone : 0.0;
    z.floating_fraction = 1.0 - backbone / members;
    return z;
}

/// The pair forces whose branch midpoint lies in the band; y_i the height of
/// each force's body i.
template <Shape S>
[[nodiscard]] std::vector<PairForce> forces_in(const System<S>& sys, const std::vector<PairForce>& forces,
                                               const BulkWindow& w) {
    std::vector<PairForce> out;
    out.reserve(forces.size());
    for (const auto& f : forces)
        if (w.contains(sys.pose[f.i].x.y() - 0.5 * f.branch.y())) out.push_back(f);
    return out;
}

/// Everything measured in a band at one instant.
struct BulkSample {
    Tensor2 stress;                ///< Love's average over the band's particles
    StressInvariants inv;          ///< of `stress`
    double solid_fraction = 0.0;   ///< area fraction inside the band
    Coordination z;                ///< of the band's particles
    Anisotropy anisotropy;         ///< from the tensors, of the band's pairs
    Anisotropy fitted;             ///< from the histograms, of the band's pairs
    std::vector<PairForce> forces; ///< the band's force-bearing pairs
    std::size_t particles = 0;     ///< particles with their centre in the band
};

/// All bulk measures in band `w` of a cell of width L: pair and wall groups,
/// their pair forces (pair_forces(pairs, h), computed once by the caller),
/// forces = impulses / h.
template <Shape S, ContactLaw P, ContactLaw W>
[[nodiscard]] BulkSample measure_bulk(const System<S>& sys, const ContactGroup<P>& pairs, const ContactGroup<W>& walls,
                                      const std::vector<PairForce>& pair_forces_of_pairs, double h,
                                      const BulkWindow& w, double width) {
    BulkSample b;
    const auto inside = particles_in(sys, w);
    for (char c : inside) b.particles += c != 0;
    b.stress = love_stress(inside, h, width * w.height(), pairs, walls);
    b.inv = invariants(b.stress);
    b.solid_fraction = solid_fraction_in(sys, w, width);
    const auto edges = force_bearing_pairs(pairs);
    b.z = coordination_in(inside, edges, floating_particles(sys.particle_count(), edges, walls));
    b.forces = forces_in(sys, pair_forces_of_pairs, w);
    b.anisotropy = anisotropy_from_tensors(b.forces);
    b.fitted = anisotropy_from_histograms(b.forces);
    return b;
}

/// The same, computing the pair forces itself.
template <Shape S, ContactLaw P, ContactLaw W>
[[nodiscard]] BulkSample measure_bulk(const System<S>& sys, const ContactGroup<P>& pairs, const ContactGroup<W>& walls,
                                      double h, const BulkWindow& w, double width) {
    return measure_bulk(sys, pairs, walls, pair_forces(pairs, h), h, w, width);
}

}  // namespace gouge
