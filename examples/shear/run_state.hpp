#pragma once
// What a gouge-shear run accumulates besides the cell, and the checkpoint's
// format: its magic, version and the options a resumed run must repeat.
#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "gouge/collide/polygon_polygon.hpp"
#include "gouge/solver/step_report.hpp"
#include "gouge/version.hpp"
#include "shear/options.hpp"

namespace gouge_shear {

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

inline constexpr std::uint64_t checkpoint_magic = 0x31544b4345484347ull;  // "GCHECKT1"
inline constexpr std::uint32_t checkpoint_version = 3;  // 3: eight stage times

/// The options that decide the trajectory and its sampling: a resumed run must
/// be given the same (not --threads: any count gives the same trajectory).
inline nlohmann::json trajectory_settings(const Options& o) {
    const auto& c = o.cell;
    return {{"particles", c.particles}, {"dmin", c.d_min}, {"dmax", c.d_max}, {"width", c.width},
            {"pressure", c.pressure}, {"inertial-number", c.inertial_number}, {"strain", c.strain},
            {"strain-per-step", c.strain_per_step}, {"dt", c.dt}, {"theta", c.theta},
            {"overlap-correction", c.overlap_correction}, {"alert", c.alert}, {"alert-sweep", c.alert_sweep}, {"redetect", c.redetect}, {"tol", c.tolerance},
            {"max-iter", c.max_iterations}, {"conjugate-gradient", c.conjugate_gradient}, {"relaxation", c.relaxation}, {"skip-open", c.skip_open}, {"check-every", c.check_every}, {"overlap-per-step", o.overlap_per_step}, {"max-strips", c.max_strips}, {"wall-mass", c.wall_mass}, {"seed", c.seed}, {"mu-s", o.mu_s},
            {"mu-r", o.mu_r}, {"shape", o.shape}, {"sides", o.sides}, {"vtk-every", o.vtk_every},
            {"bulk-margin", o.bulk_margin}, {"cell", o.cell_kind},
            {"profile-classes", o.profile_classes}, {"version", gouge::version_string},
            {"polygon-contacts", o.shape == "polygon" ? nlohmann::json(gouge::polygon_contact_revision) : nlohmann::json()}};
}

/// The fingerprint's keys that are not options: what the library did, not what it was told.
inline bool is_library_revision(const std::string& key) { return key == "polygon-contacts"; }

/// The value of a trajectory setting added after checkpoints were first written, for a
/// checkpoint written before it (whose fingerprint `then` lacks the key); null for the others.
inline nlohmann::json value_before_the_option(const std::string& key, const nlohmann::json& then) {
    if (key == "polygon-contacts")  // polygon contacts before the far end (revision 1); none for disks
        return then.value("shape", std::string()) == "polygon" ? nlohmann::json(1) : nlohmann::json();
    if (key == "check-every") return 1;  // every sweep was tested
    if (key == "alert-sweep") return 0.0;  // the fixed alert
    if (key == "redetect") return 0;
    if (key == "overlap-per-step") return 0.0;  // no test per contact
    return nullptr;
}

}  // namespace gouge_shear
