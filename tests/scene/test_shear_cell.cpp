// A small sheared cell: the stress measured from the contacts agrees with the
// tractions of the walls (time averages over the last half of the strain).
#include <catch2/catch.hpp>

#include "gouge/analysis/bulk_window.hpp"
#include "gouge/analysis/steady_state.hpp"
#include "gouge/scene/cell_measures.hpp"
#include "gouge/scene/shear_cell.hpp"
#include "gouge/scene/state_hash.hpp"

using namespace gouge;

namespace {

template <class Law>
void check_cell(Law law, std::size_t n, double strain, bool restore, double overlap_bound) {
    ShearCellSettings s;
    s.particles = n;
    s.strain = strain;
    s.seed = 3;
    if (restore) s.overlap_correction = 1.0;  // the gap term g/h
    ShearCell<Disk, Law> cell(s, law);
    cell.compact();
    REQUIRE(cell.compacted());
    const double nu0 = cell.solid_fraction();
    CHECK(nu0 > 0.78);
    CHECK(nu0 < 0.86);
    cell.start_shear();
    std::vector<double> g, syy, sxy, wsxy, qp, conv, inum, overlap, bsyy, bsxy, bsyx;
    while (cell.strain() < strain) {
        const auto c = cell.step();
        const auto m = measure(cell);
        const auto& sys = cell.system();
        const auto b = measure_bulk(sys, cell.stepper().pair_contacts(), cell.stepper().wall_contacts(), cell.dt(),
                                    BulkWindow{sys.wall[0].y + 3.0, sys.wall[1].y - 3.0}, cell.width());
        bsyy.push_back(b.stress.yy);
        bsxy.push_back(b.stress.xy);
        bsyx.push_back(b.stress.yx);
        g.push_back(c.strain);
        syy.push_back(m.stress.yy);
        sxy.push_back(m.stress.xy);
        wsxy.push_back(m.wall_sxy);
        qp.push_back(m.inv.q_over_p);
        conv.push_back(c.report.solve.converged);
        inum.push_back(m.inertial_number);
        overlap.push_back(c.report.max_overlap);
    }
    const double from = 0.5 * strain;
    const auto m_syy = statistics_from(g, syy, from), m_sxy = statistics_from(g, sxy, from);
    const auto m_wall = statistics_from(g, wsxy, from), m_qp = statistics_from(g, qp, from);
    INFO("sigma_yy " << m_syy.mean << " sigma_xy " << m_sxy.mean << " wall " << m_wall.mean << " q/p " << m_qp.mean);
    CHECK(m_syy.mean == Approx(s.pressure).epsilon(0.02));
    CHECK(m_sxy.mean == Approx(m_wall.mean).epsilon(0.02));
    // the band away from the walls transmits the same tractions (momentum balance)
    const auto b_syy = statistics_from(g, bsyy, from), b_sxy = statistics_from(g, bsxy, from);
    const auto b_syx = statistics_from(g, bsyx, from);
    INFO("bulk sigma_yy " << b_syy.mean << " +- " << b_syy.sem << " sigma_xy " << b_sxy.mean << " +- " << b_sxy.sem
                          << " sigma_yx " << b_syx.mean);
    // The band holds about 100 disks over a strain of 0.15: its blocking error rests
    // on a few blocks and is itself uncertain by tens of per cent, so the margin
    // adds 4 % of σ_n (a round-off change of the trajectory gave ⟨σ_yy⟩ = 0.967 ± 0.006
    // in the rolling case). The cell's volume in place of the window's would be
    // off by the ratio of their heights (the window leaves out 6 d of the cell's).
    CHECK(std::abs(b_syy.mean - s.pressure) < 3.0 * b_syy.sem + 0.04 * s.pressure);
    CHECK(std::abs(b_sxy.mean - m_wall.mean) < 3.0 * b_sxy.sem + 0.04 * s.pressure);
    // (q/p itself is checked against recorded multi-seed bands by the physics.bands test)
    CHECK(statistics_from(g, conv, 0.0).mean > 0.95);  // capped steps end near tolerance (quad < 2 tol)
    CHECK(statistics_from(g, inum, from).mean < 1.5e-3);
    CHECK(*std::max_element(overlap.begin(), overlap.end()) < overlap_bound);
}

/// What the solver did over `steps` shear steps of a cell.
struct SolverTally {
    double sweeps = 0.0, converged = 0.0, worst_error = 0.0;  ///< sweeps, converged steps, worst natural-map error
    double updates = 0.0, skipped = 0.0;                      ///< local solves made and not made
    int tallied = 0;                                          ///< steps whose tally was checked (one solve)
};
template <class Cell>
SolverTally shear_steps(Cell& cell, int steps) {
    SolverTally t;
    for (int k = 0; k < steps; ++k) {
        const auto c = cell.step();
        t.sweeps += c.report.solve.iterations;
        t.converged += c.report.solve.converged;
        t.worst_error = std::max(t.worst_error, c.report.natural_map_error);
        t.updates += static_cast<double>(c.report.solve.updates);
        t.skipped += static_cast<double>(c.report.solve.skipped);
        // every sweep either updated a contact or skipped it (a step solved again after a
        // redetection has had other rows in its earlier solves)
        const auto rows = cell.stepper().pair_contacts().size() + cell.stepper().wall_contacts().size();
        if (c.report.redetections == 0) {
            REQUIRE(c.report.solve.updates + c.report.solve.skipped ==
                    rows * static_cast<std::size_t>(c.report.solve.iterations));
            ++t.tallied;
        }
        if (c.report.solve.converged) REQUIRE(c.report.solve.last_sweep_skipped == 0);  // it ended on a full sweep
    }
    REQUIRE(t.tallied > steps / 2);  // most steps are solved once
    return t;
}

}  // namespace

TEST_CASE("Sheared disks (Coulomb): sigma_yy = sigma_n and sigma_xy = wall traction", "[scene][shear]") {
    check_cell(Coulomb(0.4), 200, 0.3, false, 0.02);
}

TEST_CASE("Sheared disks (rolling friction): sigma_yy = sigma_n and sigma_xy = wall traction", "[scene][shear]") {
    // with the gap term max(g, 0)/h overlaps are never pushed apart: the NLGS's
    // residual lets them drift (0.04 d after this run, docs/method.md)
    check_cell(RollingFriction(0.4, 0.1), 200, 0.3, false, 0.05);
}

TEST_CASE("Sheared disks, gap term g/h: the same stresses and overlaps below 0.5 % of d", "[scene][shear]") {
    check_cell(RollingFriction(0.4, 0.1), 200, 0.3, true, 0.005);
}

TEST_CASE("NNCG-accelerated NLGS: a sheared cell's steps in fewer sweeps, to the same accuracy", "[scene][shear]") {
    ShearCellSettings s;
    s.particles = 200;
    s.seed = 4;
    s.skip_open = 0;  // the plain NLGS against NNCG (which never skips)
    ShearCell<Disk, RollingFriction> plain(s, RollingFriction(0.4, 0.1));
    plain.compact();
    plain.start_shear();
    for (int k = 0; k < 100; ++k) plain.step();
    ShearCell<Disk, RollingFriction> accelerated = plain;  // the same state
    accelerated.set_conjugate_gradient(true);
    const SolverTally plain_tally = shear_steps(plain, 40);
    const double plain_sweeps = plain_tally.sweeps, plain_converged = plain_tally.converged, plain_error = plain_tally.worst_error;
    const SolverTally cg_tally = shear_steps(accelerated, 40);
    const double cg_sweeps = cg_tally.sweeps, cg_converged = cg_tally.converged, cg_error = cg_tally.worst_error;
    INFO("sweeps " << plain_sweeps << " against " << cg_sweeps << "; worst natural-map error " << plain_error
                   << " against " << cg_error);
    CHECK(plain_converged == 40.0);
    CHECK(cg_converged == 40.0);
    CHECK(cg_sweeps < 0.8 * plain_sweeps);
    CHECK(cg_error < 2.0 * plain_error);  // it stops on the same norms, after a sweep
}

TEST_CASE("Relaxed NLGS: the compaction ignores it, and the shear's steps converge to the same accuracy", "[scene][shear]") {
    ShearCellSettings s;
    s.particles = 200;
    s.seed = 4;
    s.skip_open = 0;  // relaxation alone
    ShearCell<Disk, RollingFriction> plain(s, RollingFriction(0.4, 0.1));
    s.relaxation = 0.7;  // the projection of omega > 1 is checked by the unit test of the relaxed update
    INFO("relaxation " << s.relaxation);
    ShearCell<Disk, RollingFriction> relaxed(s, RollingFriction(0.4, 0.1));
    plain.compact();
    relaxed.compact();
    for (std::size_t b = 0; b < plain.system().particle_count(); ++b) {  // the same packing, to the bit
        REQUIRE(plain.system().pose[b].x.x() == relaxed.system().pose[b].x.x());
        REQUIRE(plain.system().pose[b].x.y() == relaxed.system().pose[b].x.y());
    }
    plain.start_shear();
    relaxed.start_shear();
    const SolverTally plain_tally = shear_steps(plain, 60);
    const double plain_sweeps = plain_tally.sweeps, plain_converged = plain_tally.converged, plain_error = plain_tally.worst_error;
    const SolverTally relaxed_tally = shear_steps(relaxed, 60);
    const double relaxed_sweeps = relaxed_tally.sweeps, relaxed_converged = relaxed_tally.converged, relaxed_error = relaxed_tally.worst_error;
    INFO("sweeps " << plain_sweeps << " against " << relaxed_sweeps);
    CHECK(relaxed_sweeps != plain_sweeps);  // the relaxation reached the solver
    INFO("worst natural-map error " << plain_error << " against " << relaxed_error);
    INFO("steps converged " << plain_converged << " against " << relaxed_converged);
    CHECK(plain_converged >= 55.0);  // the first steps after the compaction may reach the cap
    CHECK(relaxed_converged >= plain_converged - 3.0);
    // the stopping test reads the exact solve's step, not the relaxed one: the same accuracy
    CHECK(relaxed_error < 2.0 * plain_error);
    CHECK(relaxed_error > 0.2 * plain_error);
}

TEST_CASE("Skipping open contacts: fewer local solves, to the same accuracy, on 1 and 2 threads", "[scene][shear]") {
    ShearCellSettings s;
    s.particles = 300;  // wide enough for the strips of the NLGS (4 or more)
    s.seed = 4;
    s.skip_open = 0;  // the default, said here: the comparison needs it
    ShearCell<Disk, RollingFriction> plain(s, RollingFriction(0.4, 0.1));
    plain.compact();
    plain.start_shear();
    for (int k = 0; k < 60; ++k) plain.step();
    ShearCell<Disk, RollingFriction> skipping = plain;  // the same state
    skipping.set_skip_open(64);
    ShearCell<Disk, RollingFriction> two_threads = skipping;
    two_threads.set_threads(2);
    REQUIRE(strip_count(plain.width(), s.d_max + s.alert) >= 4);  // the solves run on the strips
    const SolverTally p = shear_steps(plain, 40), k = shear_steps(skipping, 40), t = shear_steps(two_threads, 40);
    INFO("updates " << p.updates << " against " << k.updates << " (" << k.skipped << " skipped); sweeps " << p.sweeps
                    << " against " << k.sweeps << "; worst natural-map error " << p.worst_error << " against "
                    << k.worst_error);
    CHECK(p.skipped == 0.0);
    CHECK(k.skipped > 0.0);
    CHECK(k.updates < 0.9 * p.updates);
    CHECK(k.converged >= p.converged - 1.0);
    // a solve stops only on a sweep of every contact: the same stopping test, the same accuracy
    CHECK(k.worst_error < 2.0 * p.worst_error);
    // the skipping state is the rows' own: the same trajectory on any thread count
    CHECK(gouge::state_hash(two_threads.system()) == gouge::state_hash(skipping.system()));
    CHECK(t.updates == k.updates);
}

TEST_CASE("Shear cell settings: invalid values are refused with a sentence", "[scene]") {
    ShearCellSettings s;
    s.d_min = 2.0;
    s.d_max = 1.0;
    CHECK_THROWS_WITH(s.validate(), Catch::Contains("dmin"));
    s = ShearCellSettings{};
    s.pressure = -1;
    CHECK_THROWS_WITH(s.validate(), Catch::Contains("pressure"));
    s = ShearCellSettings{};
    s.particles = 1;
    CHECK_THROWS_AS(s.validate(), Error);
    s = ShearCellSettings{};
    s.check_every = 0;
    CHECK_THROWS_WITH(s.validate(), Catch::Contains("check-every"));
    StepSettings st;
    st.nlgs.check_every = 65;
    CHECK_THROWS_WITH(st.validate(), Catch::Contains("check-every"));
    s = ShearCellSettings{};
    s.overlap_per_step = -1e-4;
    CHECK_THROWS_WITH(s.validate(), Catch::Contains("overlap-per-step"));
    st = StepSettings{};
    st.nlgs.normal_jump = -1.0;
    CHECK_THROWS_WITH(st.validate(), Catch::Contains("normal jump"));
}

TEST_CASE("Shear cell settings reach the shear's step: the fixed alert turns redetection off, the test per contact", "[scene]") {
    std::vector<Pose> packing;  // the compaction's, the same bits whatever the shear's settings
    auto shear_step = [&packing](double alert_sweep, int redetect, std::optional<double> overlap_per_step) {
        ShearCellSettings s;
        s.particles = 40;
        s.alert_sweep = alert_sweep;
        s.redetect = redetect;
        s.overlap_per_step = overlap_per_step;
        ShearCell<Disk, Coulomb> cell(s, Coulomb(0.4));
        cell.compact();
        const auto& pose = cell.system().pose;
        if (packing.empty()) packing = pose;
        for (std::size_t b = 0; b < pose.size(); ++b) {
            REQUIRE(pose[b].x.x() == packing[b].x.x());
            REQUIRE(pose[b].x.y() == packing[b].x.y());
            REQUIRE(pose[b].theta == packing[b].theta);
        }
        cell.start_shear();
        return std::pair{cell.stepper().settings(), cell.dt()};
    };
    const auto [defaults, h] = shear_step(1.0, 2, std::nullopt);
    CHECK(defaults.alert_sweep == 1.0);
    CHECK(defaults.redetect == 2);
    CHECK(defaults.nlgs.normal_jump == 0.0);  // disks: no test per contact unless asked
    const auto fixed = shear_step(0.0, 2, 0.0).first;  // redetection needs a swept alert: passed on as 0
    CHECK(fixed.alert_sweep == 0.0);
    CHECK(fixed.redetect == 0);
    const auto per_contact = shear_step(1.0, 2, 1e-5).first;  // ε d / h, lengths in d; one that would bind
    CHECK(per_contact.nlgs.normal_jump == Approx(1e-5 / h).epsilon(1e-12));

    // polygons test every contact by default (polygon_overlap_per_step); 0 turns it off
    auto polygon_step = [](std::optional<double> overlap_per_step) {
        ShearCellSettings s;
        s.particles = 40;
        s.overlap_per_step = overlap_per_step;
        ShearCell<RegularPolygon<4>, Coulomb> cell(s, Coulomb(0.4));
        cell.compact();
        cell.start_shear();
        CHECK(cell.overlap_per_step() == overlap_per_step.value_or(polygon_overlap_per_step));
        return std::pair{cell.stepper().settings(), cell.dt()};
    };
    const auto [squares, h4] = polygon_step(std::nullopt);
    CHECK(squares.nlgs.normal_jump == Approx(polygon_overlap_per_step / h4).epsilon(1e-12));
    CHECK(polygon_step(0.0).first.nlgs.normal_jump == 0.0);
}
