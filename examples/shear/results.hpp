#pragma once
// gouge-shear's results: summary.json (every steady-state mean with its
// standard error by block averaging, the bulk window's measures, the run's
// settings and costs), pdf.csv, profiles.csv, the network pictures, and the
// summary printed on the console.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <initializer_list>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "gouge/analysis/anisotropy.hpp"
#include "gouge/analysis/force_pdf.hpp"
#include "gouge/analysis/height_profiles.hpp"
#include "gouge/analysis/steady_state.hpp"
#include "gouge/io/atomic_file.hpp"
#include "gouge/io/csv_writer.hpp"
#include "gouge/io/network_picture.hpp"
#include "gouge/io/png_network.hpp"
#include "gouge/io/svg_network.hpp"
#include "gouge/io/vtk_writer.hpp"
#include "gouge/scene/state_hash.hpp"
#include "shear/run_state.hpp"

namespace gouge_shear {

/// What a run produced, for its results.
struct RunRecord {
    const Options& options;
    RunState& state;
    const gouge::ForcePdf& pdf;       ///< forces of the whole cell over the last half
    const gouge::ForcePdf& bulk_pdf;  ///< those of the bulk window
    const gouge::HeightProfiles& profiles;
    const std::optional<gouge::VtkSeries>& vtk;
    std::string status, message;  ///< "completed", "interrupted" or "failed", and why
    double wall_seconds = 0.0;    ///< of all sessions of the run
    long sample_every = 1;        ///< steps between samples
};

/// summary.json's content.
template <class Cell>
nlohmann::json summary_json(RunRecord& r, const Cell& cell) {
    const Options& o = r.options;
    const auto& s = cell.settings();
    RunState& st = r.state;
    auto& series = st.series;
    const double dt = cell.dt();
    const long sample_every = r.sample_every;
    const gouge::ForcePdf &pdf = r.pdf, &bulk_pdf = r.bulk_pdf;
    const gouge::HeightProfiles& profiles = r.profiles;
    const auto& vtk = r.vtk;
    const std::string &status = r.status, &message = r.message;
    const double wall_seconds = r.wall_seconds;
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
        const auto fit = fp.fit_with_errors(o.pdf);
        return nlohmann::json{{"alpha", finite_or_null(fit.alpha)},
                              {"beta", finite_or_null(fit.beta)},
                              {"alpha_sem", finite_or_null(fit.alpha_sem)},
                              {"beta_sem", finite_or_null(fit.beta_sem)},
                              {"sem_batches", fit.batches},
                              {"alpha_range", {o.pdf.alpha_from, o.pdf.alpha_to}},
                              {"beta_range", {o.pdf.beta_from, o.pdf.beta_to}},
                              {"alpha_classes_used", fit.alpha_points},
                              {"beta_classes_used", fit.beta_points},
                              {"forces", fp.size()}};
    };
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
    const auto& law = cell.law();  // the coefficients the solver used, read from the law itself
    j["mu_s"] = law.mu_s;
    if constexpr (requires { law.mu_r; }) j["mu_r"] = law.mu_r;
    else j["mu_r"] = 0.0;  // Coulomb: no rolling resistance
    j["d_min"] = s.d_min;
    j["d_max"] = s.d_max;
    j["mean_diameter"] = cell.mean_diameter();
    j["width"] = cell.width();
    j["thickness"] = cell.thickness();
    j["dt"] = dt;
    j["theta"] = s.theta;
    j["overlap_correction"] = s.overlap_correction;
    j["shear_rate"] = cell.shear_rate();
    j["target_inertial_number"] = s.inertial_number;
    j["tolerance"] = s.tolerance;
    j["max_iterations"] = s.max_iterations;
    j["conjugate_gradient"] = s.conjugate_gradient;
    j["relaxation"] = s.relaxation;
    j["skip_open"] = s.skip_open;
    j["check_every"] = s.check_every;
    j["overlap_per_step"] = cell.overlap_per_step();
    j["alert"] = s.alert;
    j["alert_sweep"] = s.alert_sweep;
    j["redetect"] = s.redetect;
    j["max_strips"] = s.max_strips;
    j["wall_mass"] = cell.wall_mass();
    j["seed"] = s.seed;
    j["threads"] = o.threads;
    j["state_hash"] = fmt::format("{:016x}", gouge::state_hash(cell.system()));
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
    return j;
}

/// pdf.csv, profiles.csv and, if the run made a step in this session, network.svg and network.png.
template <class Cell>
void write_tables(const std::filesystem::path& dir, const RunRecord& r, const Cell& cell, bool stepped) {
    const auto& pdf = r.pdf;
    const auto& profiles = r.profiles;
    const double dt = cell.dt();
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
    if (stepped) {  // the last step's contacts are there
        const auto picture = gouge::network_picture(cell.system(), cell.stepper().pair_contacts(),
                                                    cell.stepper().wall_contacts(), dt);
        gouge::write_file_atomically(dir / "network.svg", gouge::network_svg(picture));
        gouge::write_network_png(picture, dir / "network.png", std::clamp(1600.0 / cell.width(), 4.0, 40.0));
    }

}

/// The summary on the console.
template <class Cell>
void print_summary(const nlohmann::json& j, const std::filesystem::path& dir, const RunRecord& r, const Cell& cell) {
    const Options& o = r.options;
    const auto& s = cell.settings();
    const auto& vtk = r.vtk;
    const double from = 0.5 * s.strain, wall_seconds = r.wall_seconds;
    const double steps_d = std::max(1.0, double(r.state.step));
    const double sum_iter = r.state.sum_iter, converged = double(r.state.converged), max_overlap = r.state.max_overlap;
    const auto pdf_fit = r.pdf.fit(o.pdf);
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
}

}  // namespace gouge_shear
