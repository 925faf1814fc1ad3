// gouge-shear: a polydisperse disk packing sheared between rough walls at
// constant confining stress, periodic in x (the cell of Estrada et al. 2011).
// Writes summary.json, timeseries.csv, pdf.csv, network.svg and network.png to
// --out, and VTK snapshots to --out/vtk every --vtk-every steps.
#include <atomic>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <iostream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "gouge/gouge.hpp"
#include "gouge/io/png_network.hpp"

namespace {

std::atomic<bool> stop_requested{false};
extern "C" void on_signal(int) { stop_requested = true; }

struct Options {
    gouge::ShearCellSettings cell;
    double mu_s = 0.4, mu_r = 0.0;
    int threads = 1;
    std::string shape = "disk";
    int sides = 6;
    long vtk_every = 0;
    gouge::GuardSettings guard;
    gouge::ForcePdfFitSettings pdf;
    std::string out = "gouge-shear-out";
    bool quiet = false;
};

std::string duration(double s) {
    if (s < 120) return fmt::format("{:.0f}s", s);
    return fmt::format("{:.0f}m{:02.0f}s", std::floor(s / 60), std::fmod(s, 60));
}

template <class S>
std::string shape_name() {
    if constexpr (std::is_same_v<S, gouge::Disk>)
        return "disks";
    else
        return fmt::format("{}-gons", S::sides);
}

template <class S, class Law>
int run(const Options& o, Law law) {
    namespace fs = std::filesystem;
    using clock = std::chrono::steady_clock;
    const fs::path dir(o.out);
    fs::create_directories(dir);
    gouge::ShearCell<S, Law> cell(o.cell, law);
    const auto& s = cell.settings();
    fmt::print("gouge-shear {}: {} {}, d in [{}, {}] d (number mean {:.4f} d), L = {:.2f} d, mu_s = {}, mu_r = {}\n",
               gouge::version_string, s.particles, shape_name<S>(), s.d_min, s.d_max, cell.mean_diameter(), cell.width(),
               o.mu_s, o.mu_r);
    fmt::print("time step {:.4g}, shear rate {:.4g}, target I = {:.3g}, strain {}, tol {:.4g}, cap {}\n", cell.dt(),
               cell.shear_rate(), s.inertial_number, s.strain, s.tolerance, s.max_iterations);
    const auto t_start = clock::now();
    const int compaction_steps = cell.compact([&](int k, double H) {
        if (!o.quiet) fmt::print("  compacting: step {:6d}  thickness {:.3f}  nu {:.4f}\n", k, H, cell.solid_fraction());
        std::fflush(stdout);
    });
    fmt::print("compacted in {} steps ({}): nu = {:.4f}, H = {:.3f} d\n", compaction_steps,
               cell.compacted() ? "at rest" : "step cap reached", cell.solid_fraction(), cell.thickness());
    if (!cell.compacted()) fmt::print("warning: the packing did not come to rest within the compaction cap\n");

    cell.start_shear();
    const double dt = cell.dt();
    const long total_steps = static_cast<long>(std::ceil(s.strain / (cell.shear_rate() * dt)));
    const long sample_every = std::max(1L, total_steps / 4000);
    gouge::CsvWriter csv(dir / "timeseries.csv",
                         {"step", "strain", "time", "q_over_p", "p", "q", "solid_fraction", "sigma_xx", "sigma_xy",
                          "sigma_yx", "sigma_yy", "principal_angle", "asymmetry", "wall_sigma_yy", "wall_sigma_xy",
                          "thickness", "coordination", "coordination_backbone", "floating_fraction", "iterations",
                          "converged", "quad", "maxm", "natural_map_error", "natural_map_error_walls", "contacts", "active_contacts",
                          "max_overlap", "inertial_number", "a_c", "a_n", "a_t", "theta_c", "theta_n",
                          "theta_t", "harmonic_q_over_p", "a_c_fit", "a_n_fit", "a_t_fit", "mean_normal_force"});
    std::size_t side_side = 0;
    std::vector<double> strain, qp, nu, z, zb, fl, syy, sxy, wsyy, wsxy, asym, angle, inum, err;
    std::vector<double> ac, an, at, thc, harm, ac_fit, an_fit, at_fit, harm_fit;
    gouge::ForcePdf pdf;
    std::optional<gouge::VtkSeries> vtk;
    if (o.vtk_every > 0) vtk.emplace(dir / "vtk");
    double step_seconds = 0.0, sum_iter = 0.0, sum_contacts = 0.0, max_overlap = 0.0;
    double stage[4] = {0, 0, 0, 0};
    std::size_t updates = 0, converged = 0;
    long step = 0;
    std::string status = "completed", message;
    const auto t_shear = clock::now();
    double next_report = 0.0;
    // the run's observers, called after every step: solver statistics,
    // the recorded time series, progress lines
    auto solver_statistics = [&](const gouge::CellSample& c, const auto&) {
        const auto& r = c.report;
        ++step;
        step_seconds += r.seconds_detect + r.seconds_build + r.seconds_solve + r.seconds_integrate;
        stage[0] += r.seconds_detect;
        stage[1] += r.seconds_build;
        stage[2] += r.seconds_solve;
        stage[3] += r.seconds_integrate;
        updates += r.solve.updates;
        converged += r.solve.converged;
        sum_iter += r.solve.iterations;
        sum_contacts += static_cast<double>(r.pair_contacts + r.wall_contacts);
        side_side += r.side_side_pairs;
        max_overlap = std::max(max_overlap, r.max_overlap);
    };
    auto time_series = [&](const gouge::CellSample& c, const auto&) {
        if (step % sample_every != 0) return;
        const auto& r = c.report;
        strain.push_back(c.strain);
        qp.push_back(c.inv.q_over_p);
        nu.push_back(c.solid_fraction);
        z.push_back(c.z.z);
        zb.push_back(c.z.z_backbone);
        fl.push_back(c.z.floating_fraction);
        syy.push_back(c.stress.yy);
        sxy.push_back(c.stress.xy);
        wsyy.push_back(c.wall_syy);
        wsxy.push_back(c.wall_sxy);
        asym.push_back(c.inv.asymmetry);
        angle.push_back(c.inv.angle);
        inum.push_back(c.inertial_number);
        err.push_back(r.natural_map_error);
        // microstructure: anisotropies both ways, and the forces of the PDF over the last half
        const auto forces = gouge::pair_forces(cell.stepper().pair_contacts(), dt);
        const auto a = gouge::anisotropy_from_tensors(forces);
        const auto af = gouge::anisotropy_from_histograms(forces);
        ac.push_back(a.a_c), an.push_back(a.a_n), at.push_back(a.a_t), thc.push_back(a.theta_c);
        harm.push_back(a.harmonic_q_over_p());
        ac_fit.push_back(af.a_c), an_fit.push_back(af.a_n), at_fit.push_back(af.a_t);
        harm_fit.push_back(af.harmonic_q_over_p());
        if (c.strain >= 0.5 * s.strain) pdf.add(forces);
        csv.row({double(step), c.strain, c.time, c.inv.q_over_p, c.inv.p, c.inv.q, c.solid_fraction, c.stress.xx,
                 c.stress.xy, c.stress.yx, c.stress.yy, c.inv.angle, c.inv.asymmetry, c.wall_syy, c.wall_sxy,
                 c.thickness, c.z.z, c.z.z_backbone, c.z.floating_fraction, double(r.solve.iterations),
                 double(r.solve.converged), r.solve.quad, r.solve.maxm, r.natural_map_error,
                 r.natural_map_error_walls, double(r.pair_contacts + r.wall_contacts), double(r.active_contacts),
                 r.max_overlap, c.inertial_number, a.a_c, a.a_n, a.a_t, a.theta_c, a.theta_n, a.theta_t,
                 a.harmonic_q_over_p(), af.a_c, af.a_n, af.a_t, a.mean_fn});
    };
    auto snapshots = [&](const gouge::CellSample& c, const auto& sc) {
        if (vtk && step % o.vtk_every == 0)
            vtk->write(c.time, sc.system(), sc.stepper().pair_contacts(), sc.stepper().wall_contacts(), dt);
    };
    auto progress = [&](const gouge::CellSample& c, const auto&) {
        if (c.strain < next_report || o.quiet) return;
        const auto& r = c.report;
        const double el = std::chrono::duration<double>(clock::now() - t_shear).count();
        const double eta = c.strain > 0 ? el * (s.strain - c.strain) / c.strain : 0.0;
        fmt::print("  strain {:5.3f}  q/p {:6.3f}  nu {:.4f}  z {:.2f}  iter {:4d}  err {:.1e}  contacts {:5d}"
                   "  {:5.0f} steps/s  ETA {}\n",
                   c.strain, c.inv.q_over_p, c.solid_fraction, c.z.z, r.solve.iterations, r.natural_map_error,
                   r.pair_contacts + r.wall_contacts, step / std::max(el, 1e-9), duration(eta));
        std::fflush(stdout);
        next_report += s.strain / 50.0;
    };
    try {
        cell.shear_to(s.strain, [] { return !stop_requested; }, solver_statistics, time_series, snapshots,
                      progress, gouge::RunGuard(o.guard));
        if (stop_requested) {
            status = "interrupted";
            message = "stopped by a signal";
        }
    } catch (const gouge::Error& e) {
        status = "failed";
        message = e.what();
    }
    csv.flush();
    const double wall_seconds = std::chrono::duration<double>(clock::now() - t_start).count();
    const double from = 0.5 * s.strain;
    auto stat = [&](const std::vector<double>& v) {
        const auto m = gouge::statistics_from(strain, v, from);
        return nlohmann::json{{"mean", m.mean}, {"std", m.std}, {"samples", m.samples}};
    };
    const double steps_d = std::max(1.0, double(step));
    nlohmann::json j;
    j["status"] = status;
    if (!message.empty()) j["message"] = message;
    j["q_over_p"] = stat(qp);
    j["solid_fraction"] = stat(nu);
    j["coordination"] = stat(z);
    j["coordination_backbone"] = stat(zb);
    j["floating_fraction"] = stat(fl);
    j["inertial_number"] = stat(inum);
    j["sigma_yy"] = stat(syy);
    j["sigma_xy"] = stat(sxy);
    j["wall_sigma_yy"] = stat(wsyy);
    j["wall_sigma_xy"] = stat(wsxy);
    j["asymmetry"] = stat(asym);
    j["principal_angle"] = stat(angle);
    j["natural_map_error"] = stat(err);
    j["anisotropy"] = {{"method", "tensors (fabric and force tensors, physics.md 6)"},
                       {"a_c", stat(ac)},
                       {"a_n", stat(an)},
                       {"a_t", stat(at)},
                       {"theta_c", stat(thc)},
                       {"harmonic_q_over_p", stat(harm)},
                       {"from_histograms",
                        {{"a_c", stat(ac_fit)}, {"a_n", stat(an_fit)}, {"a_t", stat(at_fit)},
                         {"harmonic_q_over_p", stat(harm_fit)}}}};
    const auto pdf_fit = pdf.fit(o.pdf);
    auto finite_or_null = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); };
    j["pdf"] = {{"alpha", finite_or_null(pdf_fit.alpha)},
                {"beta", finite_or_null(pdf_fit.beta)},
                {"alpha_range", {o.pdf.alpha_from, o.pdf.alpha_to}},
                {"beta_range", {o.pdf.beta_from, o.pdf.beta_to}},
                {"alpha_classes_used", pdf_fit.alpha_points},
                {"beta_classes_used", pdf_fit.beta_points},
                {"forces", pdf.size()}};
    if (vtk) j["vtk_snapshots"] = vtk->frames();
    j["pressure"] = s.pressure;
    j["strain"] = cell.strain();
    j["target_strain"] = s.strain;
    j["averaged_from_strain"] = from;
    j["steps"] = step;
    j["compaction_steps"] = compaction_steps;
    j["compacted"] = cell.compacted();
    j["initial_max_overlap"] = cell.initial_overlap();
    j["particles"] = s.particles;
    j["shape"] = o.shape;
    if (o.shape == "polygon") j["sides"] = o.sides;
    j["side_side_pairs_per_step"] = double(side_side) / steps_d;
    j["mu_s"] = o.mu_s;
    j["mu_r"] = o.mu_r;
    j["d_min"] = s.d_min;
    j["d_max"] = s.d_max;
    j["mean_diameter"] = cell.mean_diameter();
    j["width"] = cell.width();
    j["thickness"] = cell.thickness();
    j["dt"] = dt;
    j["theta"] = s.theta;
    j["restore_penetration"] = s.restore_penetration;
    j["shear_rate"] = cell.shear_rate();
    j["target_inertial_number"] = s.inertial_number;
    j["tolerance"] = s.tolerance;
    j["max_iterations"] = s.max_iterations;
    j["wall_mass"] = cell.wall_mass();
    j["seed"] = s.seed;
    j["threads"] = o.threads;
    j["wall_seconds"] = wall_seconds;
    j["step_seconds"] = step_seconds;
    j["stage_seconds"] = {{"detect", stage[0]}, {"build", stage[1]}, {"solve", stage[2]}, {"integrate", stage[3]}};
    j["iterations_per_step"] = sum_iter / steps_d;
    j["contacts_per_step"] = sum_contacts / steps_d;
    j["contact_updates_per_second"] = step_seconds > 0 ? double(updates) / step_seconds : 0.0;
    j["converged_fraction"] = double(converged) / steps_d;
    j["max_overlap"] = max_overlap;
    gouge::write_file_atomically(dir / "summary.json", j.dump(2) + "\n");

    // the force PDF (classes of width 0.1 up to 10 mean forces) and the network of the last state
    {
        std::vector<double> edges;
        for (int k = 0; k <= 100; ++k) edges.push_back(0.1 * k);
        gouge::CsvWriter pcsv(dir / "pdf.csv", {"from", "to", "density", "count"});
        for (const auto& d : pdf.density(edges)) pcsv.row({d.from, d.to, d.density, double(d.count)});
        pcsv.flush();
    }
    const auto picture = gouge::network_picture(cell.system(), cell.stepper().pair_contacts(),
                                                cell.stepper().wall_contacts(), dt);
    gouge::write_file_atomically(dir / "network.svg", gouge::network_svg(picture));
    gouge::write_network_png(picture, dir / "network.png", std::clamp(1600.0 / cell.width(), 4.0, 40.0));

    auto row = [](const char* name, const nlohmann::json& v) {
        fmt::print("  {:<26} {:>10.4f} ± {:.4f}\n", name, v["mean"].get<double>(), v["std"].get<double>());
    };
    fmt::print("\nsteady state over strain [{:.2f}, {:.2f}] ({} samples):\n", from, cell.strain(),
               j["q_over_p"]["samples"].get<std::size_t>());
    row("q/p", j["q_over_p"]);
    row("solid fraction", j["solid_fraction"]);
    row("coordination z", j["coordination"]);
    row("z without floating", j["coordination_backbone"]);
    row("sigma_yy / sigma_n", nlohmann::json{{"mean", j["sigma_yy"]["mean"].get<double>() / s.pressure},
                                             {"std", j["sigma_yy"]["std"].get<double>() / s.pressure}});
    row("sigma_xy (f_x l_y)", j["sigma_xy"]);
    row("wall shear traction", j["wall_sigma_xy"]);
    row("inertial number", j["inertial_number"]);
    row("a_c", j["anisotropy"]["a_c"]);
    row("a_n", j["anisotropy"]["a_n"]);
    row("a_t", j["anisotropy"]["a_t"]);
    row("(a_c + a_n + a_t)/2", j["anisotropy"]["harmonic_q_over_p"]);
    fmt::print("  {:<26} {:>10.3f}   (f/<f> in [{}, {}])\n  {:<26} {:>10.3f}   (f/<f> in [{}, {}])\n", "PDF alpha",
               pdf_fit.alpha, o.pdf.alpha_from, o.pdf.alpha_to, "PDF beta", pdf_fit.beta, o.pdf.beta_from,
               o.pdf.beta_to);
    fmt::print("  {:<26} {:>10.1f}\n  {:<26} {:>10.3f}\n  {:<26} {:>10.3g}\n  {:<26} {:>10.3g}\n  {:<26} {:>10}\n",
               "iterations per step", sum_iter / steps_d, "converged fraction", double(converged) / steps_d,
               "contact updates / s", j["contact_updates_per_second"].get<double>(), "max overlap / d", max_overlap,
               "wall time", duration(wall_seconds));
    fmt::print("wrote {}/summary.json, timeseries.csv, pdf.csv, network.svg, network.png{}\n", dir.string(),
               vtk ? fmt::format(", vtk/ ({} snapshots)", vtk->frames()) : std::string());
    if (status == "failed") {
        fmt::print(stderr, "gouge-shear: error: {} (results up to step {} are in {})\n", message, step, dir.string());
        return 3;
    }
    if (status == "interrupted") {
        fmt::print(stderr, "gouge-shear: interrupted at step {}; partial results are in {}\n", step, dir.string());
        return 130;
    }
    return 0;
}

// The polygon side counts gouge-shear is built for: a runtime n_s dispatches
// once, here, to a fully typed simulation.
#define POLYGON_SIDES 3, 4, 5, 6, 7, 8, 10, 12, 15, 20, 30, 60

bool polygon_sides_supported(int n) {
    for (int k : {POLYGON_SIDES})
        if (k == n) return true;
    return false;
}

template <int... N>
int run_polygon(const Options& o, std::integer_sequence<int, N...>) {
    int rc = 2;
    ((o.sides == N ? (rc = run<gouge::RegularPolygon<N>>(o, gouge::Coulomb(o.mu_s)), true) : false) || ...);
    return rc;
}

}  // namespace

int main(int argc, char** argv) {
    Options o;
    auto& c = o.cell;
    long long particles = static_cast<long long>(c.particles);
    long long seed = static_cast<long long>(c.seed);
    gouge::CommandLine cli("gouge-shear",
                           "Simple shear of polydisperse disks by contact dynamics (Moreau-Jean, NLGS).\n"
                           "Lengths in nominal diameters d, stresses in sigma_n units, density 1.");
    cli.option("particles", particles, "number of disks", 2, 10000000)
        .option("mu-s", o.mu_s, "sliding friction coefficient", 0.0, 1e6)
        .option("mu-r", o.mu_r, "rolling friction coefficient (0: Coulomb law, no rolling unknown)", 0.0, 1e6)
        .option("dmin", c.d_min, "smallest diameter / d", 1e-6, 1e6)
        .option("dmax", c.d_max, "largest diameter / d", 1e-6, 1e6)
        .option("width", c.width, "cell width L / d (0: square cell)", 0.0, 1e7)
        .option("pressure", c.pressure, "confining stress sigma_n", 1e-12, 1e12)
        .option("inertial-number", c.inertial_number, "target inertial number I", 1e-9, 1.0)
        .option("strain", c.strain, "total shear strain", 1e-9, 1e3)
        .option("strain-per-step", c.strain_per_step, "strain increment per step (sets dt when --dt is 0)", 1e-12, 0.1)
        .option("dt", c.dt, "time step (0: from --strain-per-step)", 0.0, 1e6)
        .option("theta", c.theta, "theta of the Moreau-Jean scheme", 0.5, 1.0)
        .option("alert", c.alert, "alert distance / d", 0.0, 1.0)
        .option("tol", c.tolerance, "NLGS tolerance (quad norm)", 1e-14, 1.0)
        .option("max-iter", c.max_iterations, "NLGS iteration cap", 1, 100000000)
        .option("wall-mass", c.wall_mass, "top wall mass (0: rho L d)", 0.0, 1e12)
        .option("seed", seed, "random seed", 0, std::numeric_limits<long long>::max())
        .option("threads", o.threads, "threads (the solver is sequential for now: 1)", 1, 1)
        .option("shape", o.shape, "particle shape", {"disk", "polygon"})
        .option("sides", o.sides, "sides of the polygons: 3-8, 10, 12, 15, 20, 30 or 60", 3, 60)
        .option("out", o.out, "output directory")
        .option("max-overlap", o.guard.max_overlap, "stop when an overlap exceeds this (in d; 0: never)", 0.0, 1e6)
        .option("max-unconverged-steps", o.guard.max_unconverged_steps,
                "stop after this many consecutive steps at the iteration cap (0: never)", 0, 1000000000)
        .option("escape-margin", o.guard.escape_margin,
                "stop when a centre is this far beyond a wall (in d; 0: never)", 0.0, 1e6)
        .option("vtk-every", o.vtk_every, "write VTK snapshots every K steps (0: none)", 0, 1000000000)
        .option("pdf-alpha-from", o.pdf.alpha_from, "force PDF: power-law fit range start (f/<f>)", 1e-6, 1.0)
        .option("pdf-alpha-to", o.pdf.alpha_to, "force PDF: power-law fit range end", 1e-6, 1.0)
        .option("pdf-beta-from", o.pdf.beta_from, "force PDF: exponential fit range start", 0.0, 100.0)
        .option("pdf-beta-to", o.pdf.beta_to, "force PDF: exponential fit range end", 0.0, 100.0)
        .flag("restore-penetration", c.restore_penetration, "gap term g/h: overlaps are pushed apart")
        .flag("quiet", o.quiet, "no progress lines");
    try {
        if (!cli.parse(argc, argv, std::cout)) return 0;
        c.particles = static_cast<std::size_t>(particles);
        c.seed = static_cast<std::uint64_t>(seed);
        if (c.d_min > c.d_max) throw gouge::UsageError("--dmin (" + fmt::format("{}", c.d_min) +
                                                       ") must not exceed --dmax (" + fmt::format("{}", c.d_max) + ")");
        if (o.out.empty()) throw gouge::UsageError("--out: the output directory must not be empty");
        if (o.shape == "polygon" && !polygon_sides_supported(o.sides))
            throw gouge::UsageError(fmt::format("--sides: {} is not supported (3-8, 10, 12, 15, 20, 30 or 60)", o.sides));
        if (o.shape == "polygon" && o.mu_r > 0.0)
            throw gouge::UsageError("--mu-r: rolling friction is for disks; polygons resist rolling by their shape");
        if (o.pdf.alpha_from >= o.pdf.alpha_to)
            throw gouge::UsageError("--pdf-alpha-from must be below --pdf-alpha-to");
        if (o.pdf.beta_from >= o.pdf.beta_to) throw gouge::UsageError("--pdf-beta-from must be below --pdf-beta-to");
        if (cli.given("sides") && o.shape != "polygon") throw gouge::UsageError("--sides needs --shape polygon");
        c.validate();
    } catch (const gouge::UsageError& e) {
        fmt::print(stderr, "gouge-shear: error: {}\n", e.what());
        return 2;
    } catch (const gouge::Error& e) {
        fmt::print(stderr, "gouge-shear: error: {}\n", e.what());
        return 2;
    }
    std::signal(SIGINT, on_signal);
    std::signal(SIGTERM, on_signal);
    try {
        if (o.shape == "polygon") return run_polygon(o, std::integer_sequence<int, POLYGON_SIDES>{});
        if (o.mu_r > 0.0) return run<gouge::Disk>(o, gouge::RollingFriction(o.mu_s, o.mu_r));
        return run<gouge::Disk>(o, gouge::Coulomb(o.mu_s));
    } catch (const std::exception& e) {
        fmt::print(stderr, "gouge-shear: error: {}\n", e.what());
        return 3;
    }
}
