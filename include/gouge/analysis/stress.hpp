#pragma once
// Granular stress from the contact forces (Christoffersen, Mehrabadi &
// Nemat-Nasser 1981; Radjai 1998; docs/method.md, "What is measured"):
//   σ_ij = (1/V) Σ_c f_i^c ℓ_j^c,
// f^c = impulse / h on body i, ℓ^c the branch vector (j to i, minimum image);
// a wall contact's "branch" is the lever from the contact point to the
// particle's centre. Compression is positive.
#include <cmath>

#include "gouge/solver/contact_group.hpp"

namespace gouge {

/// A 2×2 tensor, not necessarily symmetric.
struct Tensor2 {
    double xx = 0.0, xy = 0.0, yx = 0.0, yy = 0.0;
};

/// Invariants of a stress tensor (from its symmetric part).
struct StressInvariants {
    double p = 0.0;          ///< mean stress (σ1 + σ2)/2
    double q = 0.0;          ///< deviatoric stress (σ1 − σ2)/2
    double q_over_p = 0.0;   ///< shear strength
    double angle = 0.0;      ///< direction of the major principal stress σ1 (rad, in (−π/2, π/2])
    double asymmetry = 0.0;  ///< |σ_xy − σ_yx| / |σ_xy + σ_yx|
};

/// Adds Σ f ⊗ ℓ of a contact group (forces = impulses / h) to `sum`.
template <ContactLaw L>
void add_force_moments(const ContactGroup<L>& g, double h, Tensor2& sum) {
    for (std::size_t c = 0; c < g.size(); ++c) {
        const Vec2 f = contact_force(g.rows[c], h);
        const Vec2& l = g.branch[c];
        sum.xx += f.x() * l.x();
        sum.xy += f.x() * l.y();
        sum.yx += f.y() * l.x();
        sum.yy += f.y() * l.y();
    }
}

/// σ = (1/V) Σ f ⊗ ℓ over all the given groups.
template <ContactLaw... L>
Tensor2 stress_tensor(double h, double volume, const ContactGroup<L>&... groups) {
    Tensor2 s;
    (add_force_moments(groups, h, s), ...);
    s.xx /= volume;
    s.xy /= volume;
    s.yx /= volume;
    s.yy /= volume;
    return s;
}

/// p, q, q/p, principal direction and asymmetry of σ.
inline StressInvariants invariants(const Tensor2& s) {
    StressInvariants v;
    const double sxy = 0.5 * (s.xy + s.yx);
    const double c = 0.5 * (s.xx + s.yy), d = 0.5 * (s.xx - s.yy);
    v.p = c;
    v.q = std::sqrt(d * d + sxy * sxy);
    v.q_over_p = c != 0.0 ? v.q / c : 0.0;
    v.angle = 0.5 * std::atan2(2.0 * sxy, s.xx - s.yy);
    const double sum = std::abs(s.xy + s.yx);
    v.asymmetry = sum > 0.0 ? std::abs(s.xy - s.yx) / sum : 0.0;
    return v;
}

}  // namespace gouge
