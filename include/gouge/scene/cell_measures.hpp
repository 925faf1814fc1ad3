#pragma once
// What an observer measures of a shear cell after a step, computed only when
// it asks (docs/method.md, "What is measured"): the stress of the contacts
// (Love–Weber), its invariants, the solid fraction, the coordination numbers,
// the traction the top wall (or the Lees–Edwards images above) exerts, and
// the inertial number at the measured pressure.
#include <cmath>
#include <cstdint>

#include "gouge/analysis/coordination.hpp"
#include "gouge/analysis/stress.hpp"

namespace gouge {

/// The cell's measures after a step.
struct CellMeasures {
    Tensor2 stress;                ///< σ from the contacts
    StressInvariants inv;          ///< p, q, q/p, direction, asymmetry
    double solid_fraction = 0.0;   ///< ν = V_p / V
    Coordination z;                ///< coordination numbers
    double wall_syy = 0.0;         ///< −F_y / L on the particles from the top wall
    double wall_sxy = 0.0;         ///< −F_x / L likewise (the wall's shear traction)
    double inertial_number = 0.0;  ///< γ̇ d √(ρ/p) with the measured p
};

/// The measures of a ShearCell (scene/shear_cell.hpp) from its last step's contacts.
template <class Cell>
[[nodiscard]] CellMeasures measure(const Cell& cell) {
    CellMeasures m;
    const double dt = cell.dt();
    const double volume = cell.width() * cell.thickness();
    const auto& stepper = cell.stepper();
    const auto& pairs = stepper.pair_contacts();
    const auto& walls = stepper.wall_contacts();
    const auto& sys = cell.system();
    m.stress = stress_tensor(dt, volume, pairs, walls);
    m.inv = invariants(m.stress);
    m.solid_fraction = cell.solid_fraction();
    m.z = coordination(sys.particle_count(), pairs, walls);
    // the top wall's force on the particles (Lees–Edwards: the images' above, across y = H)
    const std::uint32_t top = cell.lees_edwards() ? sys.lees_edwards->body : sys.wall_body(1);
    double fx = 0.0, fy = 0.0;
    auto add_force = [&](const auto& r) {
        const Vec2 f = contact_force(r, dt);
        fx += f.x();
        fy += f.y();
    };
    for (const auto& r : walls.rows)
        if (r.j == top) add_force(r);
    for (const auto& r : stepper.image_contacts().rows) add_force(r);
    m.wall_sxy = -fx / cell.width();
    m.wall_syy = -fy / cell.width();
    const auto& s = cell.settings();
    m.inertial_number =
        m.inv.p > 0.0 ? cell.shear_rate() * cell.mean_diameter() * std::sqrt(s.density / m.inv.p) : NAN;
    return m;
}

}  // namespace gouge
