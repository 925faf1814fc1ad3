// Bulk measures on a sheared cell: the torque balance behind the stress
// asymmetry (whole cell and band), and the band covering the cell giving the
// whole-cell values (the band's stress against the walls' tractions is
// checked in test_shear_cell.cpp).
#include <catch2/catch.hpp>

#include "gouge/analysis/bulk_window.hpp"
#include "gouge/analysis/steady_state.hpp"
#include "gouge/scene/shear_cell.hpp"

using namespace gouge;

namespace {

using RollingCell = ShearCell<Disk, RollingFriction>;

RollingCell sheared_cell(std::size_t n, double strain) {
    ShearCellSettings s;
    s.particles = n;
    s.strain = strain;
    s.seed = 5;
    RollingCell cell(s, RollingFriction(0.4, 0.1));
    cell.compact();
    cell.start_shear();
    while (cell.strain() < strain) cell.step();
    return cell;
}

// Σ over the particles in `inside` of the couples on them: rolling couples of
// pair and wall contacts, minus I Δω of the step (all times h: impulses).
double couples_minus_inertia(const RollingCell& cell, const std::vector<BodyMotion>& before,
                             const std::vector<char>& inside, double& scale) {
    const auto& sys = cell.system();
    double sum = 0.0;
    scale = 0.0;
    for (const auto& r : cell.stepper().pair_contacts().rows) {
        if (inside[r.i]) sum += r.R[2], scale += std::abs(r.R[2]);
        if (inside[r.j]) sum -= r.R[2], scale += std::abs(r.R[2]);
    }
    for (const auto& r : cell.stepper().wall_contacts().rows)
        if (inside[r.i]) sum += r.R[2], scale += std::abs(r.R[2]);
    for (std::size_t i = 0; i < sys.particle_count(); ++i) {
        if (!inside[i]) continue;
        const double I = sys.mass[i] * sys.shape[i].inertia_per_mass();
        sum -= I * (sys.motion[i].w - before[i].w);
        scale += std::abs(I * (sys.motion[i].w - before[i].w));
    }
    return sum;
}

}  // namespace

TEST_CASE("Torque balance: V (sigma_yx - sigma_xy) = the walls' couples - sum I dw/dt, to round-off", "[scene][bulk]") {
    RollingCell cell = sheared_cell(150, 0.02);
    const double h = cell.dt();
    for (int k = 0; k < 20; ++k) {
        const auto before = cell.system().motion;
        cell.step();
        const auto& sys = cell.system();
        const auto& pairs = cell.stepper().pair_contacts();
        const auto& walls = cell.stepper().wall_contacts();
        // the whole cell: only the wall couples survive, pair couples cancel
        const Tensor2 s = stress_tensor(h, 1.0, pairs, walls);  // Σ f ⊗ ℓ
        double scale = 0.0;
        const std::vector<char> all(sys.particle_count(), 1);
        const double rhs = couples_minus_inertia(cell, before, all, scale);
        INFO("step " << k << ": V (syx - sxy) h = " << (s.yx - s.xy) * h << ", couples - I dw = " << rhs);
        CHECK((s.yx - s.xy) * h == Approx(rhs).margin(1e-11 * scale));
        // a band of the cell: the couples on its particles, pair couples across its edges included
        const BulkWindow w{sys.wall[0].y + 2.0, sys.wall[1].y - 3.0};
        const auto inside = particles_in(sys, w);
        const Tensor2 b = love_stress(inside, h, 1.0, pairs, walls);
        const double band = couples_minus_inertia(cell, before, inside, scale);
        CHECK((b.yx - b.xy) * h == Approx(band).margin(1e-11 * scale));
        CHECK(std::abs(band) > 0.0);
    }
}

TEST_CASE("A band covering the whole cell gives the whole-cell stress, coordination and anisotropies", "[scene][bulk]") {
    RollingCell cell = sheared_cell(150, 0.02);
    cell.step();
    const auto& sys = cell.system();
    const auto& pairs = cell.stepper().pair_contacts();
    const auto& walls = cell.stepper().wall_contacts();
    const double h = cell.dt(), V = cell.width() * cell.thickness();
    const BulkWindow w{sys.wall[0].y, sys.wall[1].y};
    const auto b = measure_bulk(sys, pairs, walls, h, w, cell.width());
    const Tensor2 s = stress_tensor(h, V, pairs, walls);
    const double tol = 1e-12 * std::abs(s.yy);
    CHECK(b.stress.xx == Approx(s.xx).margin(tol));
    CHECK(b.stress.xy == Approx(s.xy).margin(tol));
    CHECK(b.stress.yx == Approx(s.yx).margin(tol));
    CHECK(b.stress.yy == Approx(s.yy).margin(tol));
    CHECK(b.solid_fraction == Approx(cell.solid_fraction()).epsilon(1e-5));  // overlaps with the walls poke out
    const auto z = coordination(sys.particle_count(), pairs, walls);
    CHECK(b.z.z == Approx(z.z).epsilon(1e-12));
    CHECK(b.z.z_backbone == Approx(z.z_backbone).epsilon(1e-12));
    CHECK(b.z.floating_fraction == Approx(z.floating_fraction).margin(1e-12));
    const auto a = anisotropy_from_tensors(pair_forces(pairs, h));
    CHECK(b.anisotropy.a_n == Approx(a.a_n).epsilon(1e-12));
    CHECK(b.particles == sys.particle_count());
    // a band holds its share: half the cell holds about half the particles and forces
    const BulkWindow lower{sys.wall[0].y, 0.5 * (sys.wall[0].y + sys.wall[1].y)};
    const auto l = measure_bulk(sys, pairs, walls, h, lower, cell.width());
    CHECK(l.particles > 50);
    CHECK(l.particles < 100);
    CHECK(l.forces.size() < b.forces.size());
}
