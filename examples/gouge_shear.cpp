// gouge-shear: a polydisperse disk packing sheared between rough walls at
// constant confining stress, periodic in x (the cell of Estrada et al. 2011).
// Writes summary.json, timeseries.csv, pdf.csv, network.svg and network.png (and,
// with --fc2d-at, Siconos fc2d problems of chosen steps) to
// --out, and VTK snapshots to --out/vtk every --vtk-every steps.
#include <atomic>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <algorithm>
#include <array>
#include <charconv>
#include <iostream>
#include <map>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "gouge/gouge.hpp"
#include "gouge/io/binary_archive.hpp"
#include "gouge/io/command_line.hpp"
#include "gouge/io/fc2d_problem.hpp"
#include "gouge/solver/fc2d_assembly.hpp"
#include "gouge/io/png_network.hpp"

namespace {

std::atomic<bool> stop_requested{false};
extern "C" void on_signal(int) { stop_requested = true; }

struct Options {
    gouge::ShearCellSettings cell;
    double mu_s = 0.4, mu_r = 0.0;
    int threads = 1;
    std::string shape = "disk";
    std::string cell_kind = "walls";
    bool restore_penetration = false;  // --restore-penetration: overlap correction 1
    int sides = 6;
    long vtk_every = 0;
    std::vector<long> fc2d_at;  // shear steps whose pair problem is written in Siconos's fc2d format
    long checkpoint_every = 2000;
    long stop_after_steps = 0;
    bool resume = false;
    gouge::GuardSettings guard;
    gouge::ForcePdfFitSettings pdf;
    double bulk_margin = 3.0;  // d: the bulk window leaves out this much along each wall
    int profile_classes = 0;   // height classes of profiles.csv; 0: about one per d
    std::string out = "gouge-shear-out";
    bool quiet = false;
};

std::string duration(double s) {
    if (s < 120) return fmt::format("{:.0f}s", s);
    const long whole = std::lround(s);  // rounded once: never "3m60s"
    return fmt::format("{}m{:02d}s", whole / 60, static_cast<int>(whole % 60));
}

template <class S>
std::string shape_name() {
    if constexpr (std::is_same_v<S, gouge::Disk>)
        return "disks";
    else
        return fmt::format("{}-gons", S::sides);
}

/// Everything a run accumulates besides the cell: written into checkpoints so
/// that a resumed run ends with the same summary and time series.
struct RunState {
    long step = 0;
    int compaction_steps = 0;
    double step_seconds = 0.0, sum_iter = 0.0, sum_contacts = 0.0, max_overlap = 0.0, next_report = 0.0;
    double wall_seconds = 0.0;  // of earlier sessions of a resumed run
    std::array<double, gouge::StageSeconds::names.size()> stage{};  // per stage, in StageSeconds' order
    std::uint64_t updates = 0, converged = 0, side_side = 0;
    std::map<std::string, std::vector<double>> series;  // sampled quantities of the summary
    std::vector<float> pdf, bulk_pdf;
    std::vector<double> vtk_times, profiles;
    std::string csv;

    template <class A>
    void save(A& a) const {
        a.put(step), a.put(compaction_steps), a.put(step_seconds), a.put(sum_iter), a.put(sum_contacts);
        a.put(max_overlap), a.put(next_report), a.put(wall_seconds), a.put(stage), a.put(updates), a.put(converged);
        a.put(side_side);
        a.put(static_cast<std::uint64_t>(series.size()));
        for (const auto& [k, v] : series) a.put(k), a.put(v);
        a.put(pdf), a.put(bulk_pdf), a.put(vtk_times), a.put(profiles), a.put(csv);
    }
    template <class A>
    void load(A& a) {
        a.get(step), a.get(compaction_steps), a.get(step_seconds), a.get(sum_iter), a.get(sum_contacts);
        a.get(max_overlap), a.get(next_report), a.get(wall_seconds), a.get(stage), a.get(updates), a.get(converged);
        a.get(side_side);
        std::uint64_t n = 0;
        a.get(n);
        series.clear();
        for (std::uint64_t k = 0; k < n; ++k) {
            std::string key;
            std::vector<double> v;
            a.get(key), a.get(v);
            series[key] = std::move(v);
        }
        a.get(pdf), a.get(bulk_pdf), a.get(vtk_times), a.get(profiles), a.get(csv);
    }
};

constexpr std::uint64_t checkpoint_magic = 0x31544b4345484347ull;  // "GCHECKT1"
constexpr std::uint32_t checkpoint_version = 3;  // 3: eight stage times

/// The options that decide the trajectory and its sampling: a resumed run must
/// be given the same (not --threads: any count gives the same trajectory).
nlohmann::json trajectory_settings(const Options& o) {
    const auto& c = o.cell;
    return {{"particles", c.particles}, {"dmin", c.d_min}, {"dmax", c.d_max}, {"width", c.width},
            {"pressure", c.pressure}, {"inertial-number", c.inertial_number}, {"strain", c.strain},
            {"strain-per-step", c.strain_per_step}, {"dt", c.dt}, {"theta", c.theta},
            {"restore-penetration", o.restore_penetration}, {"overlap-correction", c.overlap_correction}, {"alert", c.alert}, {"tol", c.tolerance},
            {"max-iter", c.max_iterations}, {"wall-mass", c.wall_mass}, {"seed", c.seed}, {"mu-s", o.mu_s},
            {"mu-r", o.mu_r}, {"shape", o.shape}, {"sides", o.sides}, {"vtk-every", o.vtk_every},
            {"bulk-margin", o.bulk_margin}, {"cell", o.cell_kind},
            {"profile-classes", o.profile_classes}, {"version", gouge::version_string}};
}

template <class S, class Law>
int run(const Options& o, Law law) {
    namespace fs = std::filesystem;
    using clock = std::chrono::steady_clock;
    const fs::path dir(o.out);
    const fs::path checkpoint = dir / "checkpoint.bin";
    if (o.resume && !fs::exists(checkpoint)) {
        fmt::print(stderr, "gouge-shear: error: --resume: no checkpoint in {} (run without --resume to start afresh)\n",
                   dir.string());
        return 2;
    }
    fs::create_directories(dir);
    gouge::ShearCell<S, Law> cell(o.cell, law);
    const auto& s = cell.settings();
    {  // the bulk window must fit in the dense cell: checked before any work, with a dense solid fraction
        const double dense_height = cell.solid_fraction() * cell.thickness() / 0.86;
        if (!cell.lees_edwards() && 2.0 * o.bulk_margin >= 0.9 * dense_height) {
            fmt::print(stderr, "gouge-shear: error: --bulk-margin {} leaves no bulk window in a cell about {:.1f} d "
                       "high once compacted (it must be below {:.1f})\n", o.bulk_margin, dense_height,
                       0.45 * dense_height);
            return 2;
        }
    }
    fmt::print("gouge-shear {}: {} {}, d in [{}, {}] d (number mean {:.4f} d), L = {:.2f} d, mu_s = {}, mu_r = {}\n",
               gouge::version_string, s.particles, shape_name<S>(), s.d_min, s.d_max, cell.mean_diameter(), cell.width(),
               o.mu_s, o.mu_r);
    fmt::print("time step {:.4g}, shear rate {:.4g}, target I = {:.3g}, strain {}, tol {:.4g}, cap {}\n", cell.dt(),
               cell.shear_rate(), s.inertial_number, s.strain, s.tolerance, s.max_iterations);
    const auto t_start = clock::now();
    RunState st;
    const nlohmann::json fingerprint = trajectory_settings(o);
    if (o.resume) {
        try {
            gouge::ArchiveReader a(checkpoint, checkpoint_magic, checkpoint_version);
            std::string saved;
            a.get(saved);
            const auto then = nlohmann::json::parse(saved);
            for (const auto& [key, value] : fingerprint.items())
                if (!then.contains(key) || then[key] != value)
                    throw gouge::UsageError(fmt::format("--resume: the checkpoint was written with --{} {}, not {}", key,
                                                        then.contains(key) ? then[key].dump() : "(unset)", value.dump()));
            cell.load(a);
            st.load(a);
            a.finish();
        } catch (const std::exception& e) {  // options differ, or the file is broken
            const bool usage = dynamic_cast<const gouge::UsageError*>(&e) != nullptr;
            fmt::print(stderr, "gouge-shear: error: {}{}\n", usage ? "" : "--resume: ", e.what());
            return 2;
        }
        fmt::print("resumed from {} at step {} (strain {:.4f})\n", checkpoint.string(), st.step, cell.strain());
    } else {
        st.compaction_steps = cell.compact([&](int k, double H) {
            if (!o.quiet) fmt::print("  compacting: step {:6d}  thickness {:.3f}  nu {:.4f}\n", k, H, cell.solid_fraction());
            std::fflush(stdout);
        });
        fmt::print("compacted in {} steps ({}): nu = {:.4f}, H = {:.3f} d\n", st.compaction_steps,
                   cell.compacted() ? "at rest" : "step cap reached", cell.solid_fraction(), cell.thickness());
        if (!cell.compacted()) fmt::print("warning: the packing did not come to rest within the compaction cap\n");
        cell.start_shear();
    }
    if (!cell.lees_edwards() && 2.0 * o.bulk_margin >= 0.9 * cell.thickness()) {
        fmt::print(stderr, "gouge-shear: error: --bulk-margin {} leaves no bulk window in a cell {:.2f} d high "
                   "(it must be below {:.2f})\n", o.bulk_margin, cell.thickness(), 0.45 * cell.thickness());
        return 2;
    }
    const double dt = cell.dt();
    const long total_steps = static_cast<long>(std::ceil(s.strain / (cell.shear_rate() * dt)));
    const long sample_every = std::max(1L, total_steps / 4000);
    gouge::CsvWriter csv(dir / "timeseries.csv",
                         {"step", "strain", "time", "q_over_p", "p", "q", "solid_fraction", "sigma_xx", "sigma_xy",
                          "sigma_yx", "sigma_yy", "principal_angle", "asymmetry", "wall_sigma_yy", "wall_sigma_xy",
                          "thickness", "coordination", "coordination_backbone", "floating_fraction", "iterations",
                          "converged", "quad", "maxm", "natural_map_error", "natural_map_error_walls", "contacts", "active_contacts",
                          "max_overlap", "inertial_number", "a_c", "a_n", "a_t", "theta_c", "theta_n",
                          "theta_t", "harmonic_q_over_p", "a_c_fit", "a_n_fit", "a_t_fit", "mean_normal_force",
                          "kinetic_energy", "a_c_exact", "a_n_exact", "a_t_exact", "harmonic_q_over_p_exact",
                          "bulk_q_over_p", "bulk_p", "bulk_q", "bulk_solid_fraction", "bulk_sigma_xx",
                          "bulk_sigma_xy", "bulk_sigma_yx", "bulk_sigma_yy", "bulk_principal_angle",
                          "bulk_coordination", "bulk_coordination_backbone", "bulk_floating_fraction", "bulk_a_c",
                          "bulk_a_n", "bulk_a_t", "bulk_theta_c", "bulk_harmonic_q_over_p", "bulk_a_c_exact",
                          "bulk_a_n_exact", "bulk_a_t_exact", "bulk_harmonic_q_over_p_exact", "bulk_particles",
                          "bulk_contacts"});
    gouge::ForcePdf pdf, bulk_pdf;
    const int profile_classes =
        o.profile_classes > 0 ? o.profile_classes : std::max(8, static_cast<int>(std::lround(cell.thickness())));
    gouge::HeightProfiles profiles(profile_classes);
    std::optional<gouge::VtkSeries> vtk;
    if (o.vtk_every > 0) vtk.emplace(dir / "vtk");
    if (o.resume) {
        csv.restore(st.csv);
        pdf.restore(st.pdf);
        bulk_pdf.restore(st.bulk_pdf);
        profiles.restore(st.profiles);
        if (vtk) vtk->restore(st.vtk_times);
    }
    auto& series = st.series;
    std::string status = "completed", message;
    const auto t_shear = clock::now();
    const long step_at_start = st.step;
    auto write_checkpoint = [&] {
        st.csv = csv.text();
        st.pdf = pdf.values();
        st.bulk_pdf = bulk_pdf.values();
        st.profiles = profiles.state();
        if (vtk) st.vtk_times = vtk->times();
        const double before = st.wall_seconds;
        st.wall_seconds += std::chrono::duration<double>(clock::now() - t_start).count();
        gouge::ArchiveWriter a;
        a.put(fingerprint.dump());
        cell.save(a);
        st.save(a);
        a.save(checkpoint, checkpoint_magic, checkpoint_version);
        st.wall_seconds = before;
    };
    // the run's observers, called after every step: solver statistics,
    // the recorded time series, snapshots, progress lines, checkpoints, failure checks
    auto solver_statistics = [&](const gouge::CellSample& c, const auto&) {
        const auto& r = c.report;
        ++st.step;
        st.step_seconds += r.seconds.total();
        const auto per_stage = r.seconds.values();
        for (std::size_t k = 0; k < st.stage.size(); ++k) st.stage[k] += per_stage[k];
        st.updates += r.solve.updates;
        st.converged += r.solve.converged;
        st.sum_iter += r.solve.iterations;
        st.sum_contacts += static_cast<double>(r.pair_contacts + r.wall_contacts);
        st.side_side += r.side_side_pairs;
        st.max_overlap = std::max(st.max_overlap, r.max_overlap);
    };
    auto time_series = [&](const gouge::CellSample& c, const auto& sc) {
        if (st.step % sample_every != 0) return;
        const auto& r = c.report;
        // kinetic energy of the particles, ½ Σ (m v² + I ω²), per unit cell area, in σ_n units
        const auto& sys = sc.system();
        double kinetic = 0.0;
        for (std::size_t i = 0; i < sys.particle_count(); ++i) {
            const auto& m = sys.motion[i];
            kinetic += 0.5 * sys.mass[i] * (m.vx * m.vx + m.vy * m.vy + sys.shape[i].inertia_per_mass() * m.w * m.w);
        }
        kinetic /= c.thickness * cell.width() * s.pressure;
        series["ke"].push_back(kinetic);
        series["strain"].push_back(c.strain);
        series["qp"].push_back(c.inv.q_over_p);
        series["nu"].push_back(c.solid_fraction);
        series["z"].push_back(c.z.z);
        series["zb"].push_back(c.z.z_backbone);
        series["fl"].push_back(c.z.floating_fraction);
        series["sxx"].push_back(c.stress.xx);
        series["syy"].push_back(c.stress.yy);
        series["sxy"].push_back(c.stress.xy);
        series["syx"].push_back(c.stress.yx);
        series["wsyy"].push_back(c.wall_syy);
        series["wsxy"].push_back(c.wall_sxy);
        series["asym"].push_back(c.inv.asymmetry);
        series["angle"].push_back(c.inv.angle);
        series["inum"].push_back(c.inertial_number);
        series["err"].push_back(r.natural_map_error);
        // microstructure: anisotropies both ways, and the forces of the PDF over the last half
        const auto forces = gouge::pair_forces(cell.stepper().pair_contacts(), dt);
        const auto a = gouge::anisotropy_from_tensors(forces);
        const auto af = gouge::anisotropy_from_histograms(forces);
        series["ac"].push_back(a.a_c), series["an"].push_back(a.a_n), series["at"].push_back(a.a_t), series["thc"].push_back(a.theta_c);
        series["harm"].push_back(a.harmonic_q_over_p());
        series["ac_fit"].push_back(af.a_c), series["an_fit"].push_back(af.a_n), series["at_fit"].push_back(af.a_t);
        // the fits estimate the model's coefficients: their prediction is the model's own
        series["harm_fit"].push_back(gouge::FourierAnisotropy{af.a_c, af.a_n, af.a_t}.harmonic_q_over_p());
        series["dxy"].push_back(c.stress.xy - c.stress.yx);
        series["ac_x"].push_back(a.exact.a_c), series["an_x"].push_back(a.exact.a_n);
        series["at_x"].push_back(a.exact.a_t), series["harm_x"].push_back(a.exact.harmonic_q_over_p());
        // the bulk: the band away from the walls
        // (Lees–Edwards: the whole cell, periodic in y)
        const double y0 = cell.bottom(), y1 = y0 + cell.thickness();
        const gouge::BulkWindow window = cell.lees_edwards()
                                             ? gouge::BulkWindow{0.0, y1, y1}
                                             : gouge::BulkWindow{y0 + o.bulk_margin, y1 - o.bulk_margin};
        const auto b = gouge::measure_bulk(sys, sc.stepper().pair_contacts(), sc.stepper().wall_contacts(), forces,
                                           dt, window, cell.width());
        const auto& ba = b.anisotropy;
        const double empty = b.particles == 0 ? NAN : 0.0;  // a momentarily empty band enters no mean
        for (const auto& [key, v] : std::initializer_list<std::pair<const char*, double>>{
                 {"b_qp", b.inv.q_over_p + empty}, {"b_nu", b.solid_fraction}, {"b_z", b.z.z + empty},
                 {"b_zb", b.z.z_backbone + empty}, {"b_fl", b.z.floating_fraction + empty},
                 {"b_dxy", b.stress.xy - b.stress.yx}, {"b_sxx", b.stress.xx}, {"b_sxy", b.stress.xy},
                 {"b_syx", b.stress.yx}, {"b_syy", b.stress.yy}, {"b_angle", b.inv.angle}, {"b_asym", b.inv.asymmetry},
                 {"b_ac", ba.a_c}, {"b_an", ba.a_n}, {"b_at", ba.a_t}, {"b_thc", ba.theta_c},
                 {"b_harm", ba.harmonic_q_over_p()}, {"b_ac_x", ba.exact.a_c}, {"b_an_x", ba.exact.a_n},
                 {"b_at_x", ba.exact.a_t}, {"b_harm_x", ba.exact.harmonic_q_over_p()}, {"b_ac_fit", b.fitted.a_c},
                 {"b_an_fit", b.fitted.a_n}, {"b_at_fit", b.fitted.a_t},
                 {"b_harm_fit", gouge::FourierAnisotropy{b.fitted.a_c, b.fitted.a_n, b.fitted.a_t}.harmonic_q_over_p()},
                 {"b_n", double(b.particles)}})
            series[key].push_back(v);
        if (c.strain >= 0.5 * s.strain) {
            pdf.add(forces);
            bulk_pdf.add(b.forces);
            const double V = cell.top_velocity();  // the velocity across the cell, and its mean shear rate V/H
            profiles.add(sys, y0, y1 - y0, cell.width(), V, V / (y1 - y0), cell.lees_edwards());
        }
        csv.row({double(st.step), c.strain, c.time, c.inv.q_over_p, c.inv.p, c.inv.q, c.solid_fraction, c.stress.xx,
                 c.stress.xy, c.stress.yx, c.stress.yy, c.inv.angle, c.inv.asymmetry, c.wall_syy, c.wall_sxy,
                 c.thickness, c.z.z, c.z.z_backbone, c.z.floating_fraction, double(r.solve.iterations),
                 double(r.solve.converged), r.solve.quad, r.solve.maxm, r.natural_map_error,
                 r.natural_map_error_walls, double(r.pair_contacts + r.wall_contacts), double(r.active_contacts),
                 r.max_overlap, c.inertial_number, a.a_c, a.a_n, a.a_t, a.theta_c, a.theta_n, a.theta_t,
                 a.harmonic_q_over_p(), af.a_c, af.a_n, af.a_t, a.mean_fn, kinetic, a.exact.a_c, a.exact.a_n,
                 a.exact.a_t, a.exact.harmonic_q_over_p(), b.inv.q_over_p, b.inv.p, b.inv.q, b.solid_fraction,
                 b.stress.xx, b.stress.xy, b.stress.yx, b.stress.yy, b.inv.angle, b.z.z, b.z.z_backbone,
                 b.z.floating_fraction, ba.a_c, ba.a_n, ba.a_t, ba.theta_c, ba.harmonic_q_over_p(), ba.exact.a_c,
                 ba.exact.a_n, ba.exact.a_t, ba.exact.harmonic_q_over_p(), double(b.particles),
                 double(b.forces.size())});
    };
    auto snapshots = [&](const gouge::CellSample& c, const auto& sc) {
        if (vtk && st.step % o.vtk_every == 0)
            vtk->write(c.time, sc.system(), sc.stepper().pair_contacts(), sc.stepper().wall_contacts(), dt);
    };
    auto progress = [&](const gouge::CellSample& c, const auto&) {
        if (c.strain < st.next_report) return;
        st.next_report += s.strain / 50.0;
        if (o.quiet) return;
        const auto& r = c.report;
        const double el = std::chrono::duration<double>(clock::now() - t_shear).count();
        const double rate = (st.step - step_at_start) / std::max(el, 1e-9);
        const double eta = rate > 0 ? (total_steps - st.step) / rate : 0.0;
        fmt::print("  strain {:5.3f}  q/p {:6.3f}  nu {:.4f}  z {:.2f}  iter {:4d}  err {:.1e}  contacts {:5d}"
                   "  {:5.0f} steps/s  ETA {}\n",
                   c.strain, c.inv.q_over_p, c.solid_fraction, c.z.z, r.solve.iterations, r.natural_map_error,
                   r.pair_contacts + r.wall_contacts, rate, duration(std::max(0.0, eta)));
        std::fflush(stdout);
    };
    auto fc2d_export = [&](const gouge::CellSample&, const auto& sc) {
        if constexpr (Law::dofs == 2) {
            if (std::find(o.fc2d_at.begin(), o.fc2d_at.end(), st.step) == o.fc2d_at.end()) return;
            const auto file = dir / fmt::format("fc2d_step_{:06d}.dat", st.step);
            gouge::write_fc2d(gouge::fc2d_problem_of(sc.stepper().pair_contacts(),
                                                     std::span<const gouge::BodyMotion>(sc.system().motion)),
                              file);
            if (!o.quiet) fmt::print("  wrote {}\n", file.string());
        }
    };
    auto checkpoints = [&](const gouge::CellSample&, const auto&) {
        if (o.checkpoint_every > 0 && st.step % o.checkpoint_every == 0) write_checkpoint();
        if (o.stop_after_steps > 0 && st.step >= o.stop_after_steps) stop_requested = true;  // a simulated interruption
    };
    try {
        cell.shear_to(s.strain, [] { return !stop_requested; }, solver_statistics, time_series, snapshots, progress,
                      fc2d_export, gouge::RunGuard(o.guard, st.step), checkpoints);
        if (stop_requested) {
            status = "interrupted";
            message = "stopped by a signal";
            write_checkpoint();
        }
    } catch (const gouge::Error& e) {
        status = "failed";
        message = e.what();
    }
    csv.flush();
    const double wall_seconds = st.wall_seconds + std::chrono::duration<double>(clock::now() - t_start).count();
    const double from = 0.5 * s.strain;
    // mean, standard deviation and standard error (block averaging) over the last half;
    // correlation_strain: the strain between effectively independent samples
    const auto& sampled = series["strain"];  // the strain between samples, as sheared
    const double sample_strain = sampled.size() >= 2 ? (sampled.back() - sampled.front()) / double(sampled.size() - 1)
                                                     : cell.shear_rate() * dt * static_cast<double>(sample_every);
    auto finite_or_null = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); };
    auto stat = [&](const char* key) {
        const auto m = gouge::statistics_from(series["strain"], series[key], from);
        return nlohmann::json{{"mean", finite_or_null(m.mean)}, {"std", finite_or_null(m.std)},
                              {"sem", finite_or_null(m.sem)}, {"sem_error", finite_or_null(m.sem_error)},
                              {"correlation_strain", finite_or_null(m.inefficiency * sample_strain)},
                              {"sem_converged", m.plateau}, {"samples", m.samples}};
    };
    // |<s_xy> - <s_yx>| / |<s_xy> + <s_yx>| of the time-averaged components, with its standard error
    // from the block-averaged difference s_xy - s_yx
    auto asymmetry_of_means = [&](const char* xy, const char* yx, const char* difference) {
        const double a = gouge::statistics_from(series["strain"], series[xy], from).mean;
        const double b = gouge::statistics_from(series["strain"], series[yx], from).mean;
        const auto d = gouge::statistics_from(series["strain"], series[difference], from);
        return nlohmann::json{{"mean", finite_or_null(std::abs(a - b) / std::abs(a + b))},
                              {"sem", finite_or_null(d.sem / std::abs(a + b))},
                              {"correlation_strain", finite_or_null(d.inefficiency * sample_strain)},
                              {"sem_converged", d.plateau}};
    };
    const long step = st.step;
    const double steps_d = std::max(1.0, double(step));
    const double step_seconds = st.step_seconds, sum_iter = st.sum_iter;
    nlohmann::json j;
    j["status"] = status;
    if (!message.empty()) j["message"] = message;
    // the summary's key of each recorded series
    for (const auto& [key, recorded] : std::initializer_list<std::pair<const char*, const char*>>{
             {"q_over_p", "qp"}, {"solid_fraction", "nu"}, {"coordination", "z"}, {"coordination_backbone", "zb"},
             {"floating_fraction", "fl"}, {"inertial_number", "inum"}, {"kinetic_energy", "ke"},
             {"sigma_yy", "syy"}, {"sigma_xy", "sxy"}, {"wall_sigma_yy", "wsyy"}, {"wall_sigma_xy", "wsxy"},
             {"asymmetry", "asym"}, {"sigma_xx", "sxx"}, {"sigma_yx", "syx"}, {"principal_angle", "angle"},
             {"natural_map_error", "err"}})
        j[key] = stat(recorded);
    {  // growth of the kinetic energy: mean over the last quarter of the strain / mean over the middle half
        const double late = gouge::statistics_from(series["strain"], series["ke"], 0.75 * s.strain).mean;
        const double middle = gouge::statistics_from(series["strain"], series["ke"], 0.25 * s.strain, 0.75 * s.strain).mean;
        j["kinetic_energy_growth"] = middle > 0.0 ? late / middle : NAN;
    }
    j["asymmetry_of_mean_stress"] = asymmetry_of_means("sxy", "syx", "dxy");
    // the anisotropies of the series whose keys start with `p` ("": the whole cell, "b_": the bulk)
    auto anisotropy_json = [&](const std::string& p) {
        auto s3 = [&](const char* tail) { return stat((p + tail).c_str()); };
        return nlohmann::json{{"a_c", s3("ac")}, {"a_n", s3("an")}, {"a_t", s3("at")}, {"theta_c", s3("thc")},
                              {"harmonic_q_over_p", s3("harm")},
                              {"exact",
                               {{"a_c", s3("ac_x")}, {"a_n", s3("an_x")}, {"a_t", s3("at_x")},
                                {"harmonic_q_over_p", s3("harm_x")}}},
                              {"from_histograms",
                               {{"a_c", s3("ac_fit")}, {"a_n", s3("an_fit")}, {"a_t", s3("at_fit")},
                                {"harmonic_q_over_p", s3("harm_fit")}}}};
    };
    j["anisotropy"] = anisotropy_json("");
    j["anisotropy"]["method"] = "tensors (fabric and force tensors, docs/method.md, What is measured)";
    auto pdf_json = [&](const gouge::ForcePdf& fp) {
        const auto fit = fp.fit(o.pdf);
        return nlohmann::json{{"alpha", finite_or_null(fit.alpha)},
                              {"beta", finite_or_null(fit.beta)},
                              {"alpha_range", {o.pdf.alpha_from, o.pdf.alpha_to}},
                              {"beta_range", {o.pdf.beta_from, o.pdf.beta_to}},
                              {"alpha_classes_used", fit.alpha_points},
                              {"beta_classes_used", fit.beta_points},
                              {"forces", fp.size()}};
    };
    const auto pdf_fit = pdf.fit(o.pdf);
    j["pdf"] = pdf_json(pdf);
    j["cell"] = cell.lees_edwards() ? "lees-edwards" : "walls";
    j["bulk"] = {{"margin", cell.lees_edwards() ? 0.0 : o.bulk_margin},
                 {"window", cell.lees_edwards()
                                ? "the whole Lees-Edwards cell (no walls)"
                                : "particles whose centre is more than the margin from both walls (stress: Love's sum "
                                  "over them; solid fraction: the particles' area inside the window; anisotropies and "
                                  "PDF: the pairs whose branch midpoint is inside); docs/method.md"},
                 {"particles", stat("b_n")},
                 {"q_over_p", stat("b_qp")},
                 {"solid_fraction", stat("b_nu")},
                 {"coordination", stat("b_z")},
                 {"coordination_backbone", stat("b_zb")},
                 {"floating_fraction", stat("b_fl")},
                 {"sigma_xx", stat("b_sxx")},
                 {"sigma_xy", stat("b_sxy")},
                 {"sigma_yx", stat("b_syx")},
                 {"sigma_yy", stat("b_syy")},
                 {"principal_angle", stat("b_angle")},
                 {"asymmetry", asymmetry_of_means("b_sxy", "b_syx", "b_dxy")},
                 {"asymmetry_per_step", stat("b_asym")},
                 {"anisotropy", anisotropy_json("b_")},
                 {"pdf", pdf_json(bulk_pdf)}};
    {  // the shear rate inside the window, from the velocity profile: its slope over the window's classes
        const auto rows = profiles.rows();
        const double H = profiles.mean_height(), m = cell.lees_edwards() ? 0.0 : o.bulk_margin;
        double n = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
        for (const auto& r : rows)
            if (std::isfinite(r.vx_over_v) && r.xi * H >= m && r.xi * H <= H - m)
                n += 1, sx += r.xi, sy += r.vx_over_v, sxx += r.xi * r.xi, sxy += r.xi * r.vx_over_v;
        const double slope = n >= 2 ? (sxy - sx * sy / n) / (sxx - sx * sx / n) : NAN;
        j["bulk"]["shear_rate_over_mean"] = finite_or_null(slope);
        const double p_bulk = 0.5 * (gouge::statistics_from(series["strain"], series["b_sxx"], from).mean +
                                     gouge::statistics_from(series["strain"], series["b_syy"], from).mean);
        j["bulk"]["inertial_number"] = finite_or_null(slope * cell.top_velocity() / H * cell.mean_diameter() *
                                                      std::sqrt(s.density / p_bulk));
    }
    if (vtk) j["vtk_snapshots"] = vtk->frames();
    j["pressure"] = s.pressure;
    j["strain"] = cell.strain();
    j["target_strain"] = s.strain;
    j["averaged_from_strain"] = from;
    j["steps"] = step;
    j["compaction_steps"] = st.compaction_steps;
    j["compacted"] = cell.compacted();
    j["initial_max_overlap"] = cell.initial_overlap();
    j["particles"] = s.particles;
    j["shape"] = o.shape;
    if (o.shape == "polygon") j["sides"] = o.sides;
    j["side_side_pairs_per_step"] = double(st.side_side) / steps_d;
    j["mu_s"] = o.mu_s;
    j["mu_r"] = o.mu_r;
    j["d_min"] = s.d_min;
    j["d_max"] = s.d_max;
    j["mean_diameter"] = cell.mean_diameter();
    j["width"] = cell.width();
    j["thickness"] = cell.thickness();
    j["dt"] = dt;
    j["theta"] = s.theta;
    j["restore_penetration"] = s.overlap_correction == 1.0;
    j["overlap_correction"] = s.overlap_correction;
    j["shear_rate"] = cell.shear_rate();
    j["target_inertial_number"] = s.inertial_number;
    j["tolerance"] = s.tolerance;
    j["max_iterations"] = s.max_iterations;
    j["wall_mass"] = cell.wall_mass();
    j["seed"] = s.seed;
    j["threads"] = o.threads;
    j["state_hash"] = fmt::format("{:016x}", cell.state_hash());
    j["resumed"] = o.resume;
    j["wall_seconds"] = wall_seconds;
    j["step_seconds"] = step_seconds;
    for (std::size_t k = 0; k < st.stage.size(); ++k)
        j["stage_seconds"][std::string(gouge::StageSeconds::names[k])] = st.stage[k];
    j["iterations_per_step"] = sum_iter / steps_d;
    j["contacts_per_step"] = st.sum_contacts / steps_d;
    j["contact_updates_per_second"] = step_seconds > 0 ? double(st.updates) / step_seconds : 0.0;
    j["converged_fraction"] = double(st.converged) / steps_d;
    j["max_overlap"] = st.max_overlap;
    gouge::write_file_atomically(dir / "summary.json", j.dump(2) + "\n");
    const double max_overlap = st.max_overlap;
    const double converged = double(st.converged);

    // the force PDF (classes of width 0.1 up to 10 mean forces) and the network of the last state
    {
        std::vector<double> edges;
        for (int k = 0; k <= 100; ++k) edges.push_back(0.1 * k);
        gouge::CsvWriter pcsv(dir / "pdf.csv", {"from", "to", "density", "count"});
        for (const auto& d : pdf.density(edges)) pcsv.row({d.from, d.to, d.density, double(d.count)});
        pcsv.flush();
    }
    {  // profiles across the height over the last half
        gouge::CsvWriter prof(dir / "profiles.csv", {"xi", "y", "solid_fraction", "vx_over_V", "omega_over_shear_rate",
                                                     "local_shear_rate_over_imposed", "samples"});
        const double H = profiles.mean_height();
        for (const auto& r : profiles.rows())
            prof.row({r.xi, r.xi * H, r.solid_fraction, r.vx_over_v, r.omega_over_rate, r.shear_rate,
                      double(profiles.samples())});
        prof.flush();
    }
    if (step > step_at_start) {  // the last step's contacts are there
        const auto picture = gouge::network_picture(cell.system(), cell.stepper().pair_contacts(),
                                                    cell.stepper().wall_contacts(), dt);
        gouge::write_file_atomically(dir / "network.svg", gouge::network_svg(picture));
        gouge::write_network_png(picture, dir / "network.png", std::clamp(1600.0 / cell.width(), 4.0, 40.0));
    }

    auto number = [](const nlohmann::json& v) { return v.is_number() ? v.get<double>() : NAN; };
    auto row = [&](const char* name, const nlohmann::json& v, const nlohmann::json& b = {}) {
        fmt::print("  {:<26} {:>9.4f} ± {:.4f} (sd {:.4f})", name, number(v["mean"]), number(v["sem"]), number(v["std"]));
        if (b.is_object()) fmt::print("   bulk {:>8.4f} ± {:.4f}", number(b["mean"]), number(b["sem"]));
        fmt::print("\n");
    };
    const auto& bulk = j["bulk"];
    fmt::print("\nsteady state over strain [{:.2f}, {:.2f}] ({} samples; mean ± standard error; bulk: {}):\n", from,
               cell.strain(), j["q_over_p"]["samples"].get<std::size_t>(),
               cell.lees_edwards() ? std::string("the whole Lees-Edwards cell")
                                   : fmt::format("more than {} d from the walls", o.bulk_margin));
    row("q/p", j["q_over_p"], bulk["q_over_p"]);
    row("solid fraction", j["solid_fraction"], bulk["solid_fraction"]);
    row("coordination z", j["coordination"], bulk["coordination"]);
    row("z without floating", j["coordination_backbone"], bulk["coordination_backbone"]);
    row("sigma_yy / sigma_n", nlohmann::json{{"mean", number(j["sigma_yy"]["mean"]) / s.pressure},
                                             {"sem", number(j["sigma_yy"]["sem"]) / s.pressure},
                                             {"std", number(j["sigma_yy"]["std"]) / s.pressure}},
        nlohmann::json{{"mean", number(bulk["sigma_yy"]["mean"]) / s.pressure},
                       {"sem", number(bulk["sigma_yy"]["sem"]) / s.pressure}});
    row("sigma_xy (f_x l_y)", j["sigma_xy"], bulk["sigma_xy"]);
    row("wall shear traction", j["wall_sigma_xy"]);
    row("inertial number", j["inertial_number"]);
    row("a_c", j["anisotropy"]["a_c"], bulk["anisotropy"]["a_c"]);
    row("a_n", j["anisotropy"]["a_n"], bulk["anisotropy"]["a_n"]);
    row("a_t", j["anisotropy"]["a_t"], bulk["anisotropy"]["a_t"]);
    row("(a_c + a_n + a_t)/2", j["anisotropy"]["harmonic_q_over_p"], bulk["anisotropy"]["harmonic_q_over_p"]);
    fmt::print("  {:<26} {:>9.2g} ± {:.2g}   bulk {:.2g} ± {:.2g}\n", "stress asymmetry (means)",
               number(j["asymmetry_of_mean_stress"]["mean"]), number(j["asymmetry_of_mean_stress"]["sem"]),
               number(bulk["asymmetry"]["mean"]), number(bulk["asymmetry"]["sem"]));
    fmt::print("  {:<26} {:>10.3f}   (f/<f> in [{}, {}])\n  {:<26} {:>10.3f}   (f/<f> in [{}, {}])\n", "PDF alpha",
               pdf_fit.alpha, o.pdf.alpha_from, o.pdf.alpha_to, "PDF beta", pdf_fit.beta, o.pdf.beta_from,
               o.pdf.beta_to);
    fmt::print("  {:<26} {:>10.1f}\n  {:<26} {:>10.3f}\n  {:<26} {:>10.3g}\n  {:<26} {:>10.3g}\n  {:<26} {:>10}\n",
               "iterations per step", sum_iter / steps_d, "converged fraction", converged / steps_d,
               "contact updates / s", j["contact_updates_per_second"].get<double>(), "max overlap / d", max_overlap,
               "wall time", duration(wall_seconds));
    fmt::print("wrote {}/summary.json, timeseries.csv, pdf.csv, profiles.csv, network.svg, network.png{}\n", dir.string(),
               vtk ? fmt::format(", vtk/ ({} snapshots)", vtk->frames()) : std::string());
    if (status == "failed") {
        fmt::print(stderr, "gouge-shear: error: {} (results up to step {} are in {})\n", message, step, dir.string());
        return 3;
    }
    if (status == "interrupted") {
        fmt::print(stderr, "gouge-shear: interrupted at step {}; partial results and checkpoint.bin are in {} "
                   "(the same command with --resume continues)\n", step, dir.string());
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
    std::string fc2d_at;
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
        .option("wall-mass", c.wall_mass, "mass of the top wall, or of the Lees-Edwards cell's height (0: rho L d)", 0.0, 1e12)
        .option("seed", seed, "random seed", 0, std::numeric_limits<long long>::max())
        .option("threads", o.threads, "OpenMP threads of the NLGS strip sweep (any count gives the same trajectory)", 1, 64)
        .option("shape", o.shape, "particle shape", {"disk", "polygon"})
        .option("cell", o.cell_kind, "the cell: rough walls (the study's), or wall-free Lees-Edwards",
                {"walls", "lees-edwards"})
        .option("sides", o.sides, "sides of the polygons: 3-8, 10, 12, 15, 20, 30 or 60", 3, 60)
        .option("out", o.out, "output directory")
        .option("max-overlap", o.guard.max_overlap, "stop when an overlap exceeds this (in d; 0: never)", 0.0, 1e6)
        .option("max-unconverged-steps", o.guard.max_unconverged_steps,
                "stop after this many consecutive steps at the iteration cap (0: never)", 0, 1000000000)
        .option("escape-margin", o.guard.escape_margin,
                "stop when a centre is this far beyond a wall (in d; 0: never)", 0.0, 1e6)
        .option("checkpoint-every", o.checkpoint_every,
                "write checkpoint.bin every K steps (and on SIGINT/SIGTERM; 0: only then)", 0, 1000000000)
        .option("stop-after-steps", o.stop_after_steps,
                "stop as if interrupted after K shear steps (tests of --resume; 0: never)", 0, 1000000000)
        .flag("resume", o.resume, "continue the run whose checkpoint.bin is in --out (same options)")
        .option("vtk-every", o.vtk_every, "write VTK snapshots every K steps (0: none)", 0, 1000000000)
        .option("fc2d-at", fc2d_at, "write the pair contacts' problem of these shear steps (K[,K...]) as "
                "Siconos fc2d files fc2d_step_K.dat (Coulomb law only)")
        .option("bulk-margin", o.bulk_margin,
                "bulk window: leave out the layers within this distance of each wall (in d)", 0.0, 1e6)
        .option("profile-classes", o.profile_classes, "height classes of profiles.csv (0: about one per d)", 0, 100000)
        .option("pdf-alpha-from", o.pdf.alpha_from, "force PDF: power-law fit range start (f/<f>)", 1e-6, 1.0)
        .option("pdf-alpha-to", o.pdf.alpha_to, "force PDF: power-law fit range end", 1e-6, 1.0)
        .option("pdf-beta-from", o.pdf.beta_from, "force PDF: exponential fit range start", 0.0, 100.0)
        .option("pdf-beta-to", o.pdf.beta_to, "force PDF: exponential fit range end", 0.0, 100.0)
        .flag("restore-penetration", o.restore_penetration, "gap term g/h: overlaps are pushed apart (--overlap-correction 1)")
        .option("overlap-correction", c.overlap_correction,
                "beta in [0, 1]: overlaps enter the gap term as beta g/h (0: left alone; 1: --restore-penetration)", 0.0, 1.0)
        .flag("quiet", o.quiet, "no progress lines");
    try {
        if (!cli.parse(argc, argv, std::cout)) return 0;
        c.particles = static_cast<std::size_t>(particles);
        c.seed = static_cast<std::uint64_t>(seed);
        c.threads = o.threads;
        c.lees_edwards = o.cell_kind == "lees-edwards";
        if (o.restore_penetration) {
            if (cli.given("overlap-correction") && c.overlap_correction != 1.0)
                throw gouge::UsageError("--restore-penetration is --overlap-correction 1; give one of them");
            c.overlap_correction = 1.0;
        }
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
        if (o.profile_classes != 0 && o.profile_classes < 3)
            throw gouge::UsageError(fmt::format("--profile-classes: {} is too few (0: automatic, or at least 3)",
                                                o.profile_classes));
        if (o.cell_kind == "lees-edwards" && o.threads > 1)
            throw gouge::UsageError(fmt::format("--threads {}: the Lees-Edwards cell solves on one thread (the NLGS "
                                                "strips do not wrap in y yet); run it with --threads 1", o.threads));
        if (!fc2d_at.empty()) {
            if (o.cell_kind == "lees-edwards")
                throw gouge::UsageError("--fc2d-at: the Lees-Edwards cell's contacts across its boundary involve the "
                                        "cell's height, which an fc2d problem cannot hold; use it with --cell walls");
            if (o.mu_r > 0.0)
                throw gouge::UsageError("--fc2d-at: fc2d problems have no rolling unknown; use it with --mu-r 0");
            for (const std::string& item : gouge::comma_items(fc2d_at)) {
                long k = 0;
                const auto r = std::from_chars(item.data(), item.data() + item.size(), k);
                if (item.empty() || r.ec != std::errc() || r.ptr != item.data() + item.size() || k < 1)
                    throw gouge::UsageError(fmt::format("--fc2d-at: '{}' is not a step number >= 1", item));
                o.fc2d_at.push_back(k);
            }
        }
        c.validate();
    } catch (const std::runtime_error& e) {  // gouge::UsageError and gouge::Error: bad input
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
