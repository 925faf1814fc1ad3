#pragma once
// gouge-shear's time series: every `every` steps it measures the cell
// (scene/cell_measures.hpp, analysis/), appends the sampled quantities the
// summary averages, writes a row of timeseries.csv, and over the last half of
// the strain adds the forces to the PDFs and the particles to the profiles.
#include <initializer_list>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "gouge/analysis/anisotropy.hpp"
#include "gouge/analysis/bulk_window.hpp"
#include "gouge/analysis/contact_forces.hpp"
#include "gouge/analysis/force_pdf.hpp"
#include "gouge/analysis/height_profiles.hpp"
#include "gouge/io/csv_writer.hpp"
#include "gouge/scene/cell_measures.hpp"

namespace gouge_shear {

/// The columns of timeseries.csv.
inline std::vector<std::string> time_series_columns() {
    return {"step", "strain", "time", "q_over_p", "p", "q", "solid_fraction", "sigma_xx", "sigma_xy",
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
                          "bulk_contacts"};
}

/// An observer for ShearCell::shear_to that samples every `every` steps.
class TimeSeriesRecorder {
public:
    TimeSeriesRecorder(long every, double bulk_margin, std::map<std::string, std::vector<double>>& series,
                       gouge::CsvWriter& csv, gouge::ForcePdf& pdf, gouge::ForcePdf& bulk_pdf,
                       gouge::HeightProfiles& profiles)
        : every_(every), bulk_margin_(bulk_margin), series_(series), csv_(csv), pdf_(pdf), bulk_pdf_(bulk_pdf),
          profiles_(profiles) {}

    /// Samples after shear step `step` if it is one of every `every`.
    template <class Cell>
    void operator()(long step, const gouge::CellSample& c, const Cell& sc) {
        if (step % every_ != 0) return;
        const gouge::CellMeasures m = gouge::measure(sc);
        const auto& r = c.report;
        // kinetic energy of the particles, ½ Σ (m v² + I ω²), per unit cell area, in σ_n units
        const auto& sys = sc.system();
        double kinetic = 0.0;
        for (std::size_t i = 0; i < sys.particle_count(); ++i) {
            const auto& m = sys.motion[i];
            kinetic += 0.5 * sys.mass[i] * (m.vx * m.vx + m.vy * m.vy + sys.shape[i].inertia_per_mass() * m.w * m.w);
        }
        kinetic /= c.thickness * sc.width() * sc.settings().pressure;
        series_["ke"].push_back(kinetic);
        series_["strain"].push_back(c.strain);
        series_["qp"].push_back(m.inv.q_over_p);
        series_["nu"].push_back(m.solid_fraction);
        series_["z"].push_back(m.z.z);
        series_["zb"].push_back(m.z.z_backbone);
        series_["fl"].push_back(m.z.floating_fraction);
        series_["sxx"].push_back(m.stress.xx);
        series_["syy"].push_back(m.stress.yy);
        series_["sxy"].push_back(m.stress.xy);
        series_["syx"].push_back(m.stress.yx);
        series_["wsyy"].push_back(m.wall_syy);
        series_["wsxy"].push_back(m.wall_sxy);
        series_["asym"].push_back(m.inv.asymmetry);
        series_["angle"].push_back(m.inv.angle);
        series_["inum"].push_back(m.inertial_number);
        series_["err"].push_back(r.natural_map_error);
        // microstructure: anisotropies both ways, and the forces of the PDF over the last half
        const auto forces = gouge::pair_forces(sc.stepper().pair_contacts(), sc.dt());
        const auto a = gouge::anisotropy_from_tensors(forces);
        const auto af = gouge::anisotropy_from_histograms(forces);
        series_["ac"].push_back(a.a_c), series_["an"].push_back(a.a_n), series_["at"].push_back(a.a_t), series_["thc"].push_back(a.theta_c);
        series_["harm"].push_back(a.harmonic_q_over_p());
        series_["ac_fit"].push_back(af.a_c), series_["an_fit"].push_back(af.a_n), series_["at_fit"].push_back(af.a_t);
        // the fits estimate the model's coefficients: their prediction is the model's own
        series_["harm_fit"].push_back(gouge::FourierAnisotropy{af.a_c, af.a_n, af.a_t}.harmonic_q_over_p());
        series_["dxy"].push_back(m.stress.xy - m.stress.yx);
        series_["ac_x"].push_back(a.exact.a_c), series_["an_x"].push_back(a.exact.a_n);
        series_["at_x"].push_back(a.exact.a_t), series_["harm_x"].push_back(a.exact.harmonic_q_over_p());
        // the bulk: the band away from the walls
        // (Lees–Edwards: the whole cell, periodic in y)
        const double y0 = sc.bottom(), y1 = y0 + sc.thickness();
        const gouge::BulkWindow window = sc.lees_edwards()
                                             ? gouge::BulkWindow{0.0, y1, y1}
                                             : gouge::BulkWindow{y0 + bulk_margin_, y1 - bulk_margin_};
        const auto b = gouge::measure_bulk(sys, sc.stepper().pair_contacts(), sc.stepper().wall_contacts(), forces,
                                           sc.dt(), window, sc.width());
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
            series_[key].push_back(v);
        if (c.strain >= 0.5 * sc.settings().strain) {
            pdf_.add(forces);
            bulk_pdf_.add(b.forces);
            const double V = sc.top_velocity();  // the velocity across the cell, and its mean shear rate V/H
            profiles_.add(sys, y0, y1 - y0, sc.width(), V, V / (y1 - y0), sc.lees_edwards());
        }
        csv_.row({double(step), c.strain, c.time, m.inv.q_over_p, m.inv.p, m.inv.q, m.solid_fraction, m.stress.xx,
                 m.stress.xy, m.stress.yx, m.stress.yy, m.inv.angle, m.inv.asymmetry, m.wall_syy, m.wall_sxy,
                 c.thickness, m.z.z, m.z.z_backbone, m.z.floating_fraction, double(r.solve.iterations),
                 double(r.solve.converged), r.solve.quad, r.solve.maxm, r.natural_map_error,
                 r.natural_map_error_walls, double(r.pair_contacts + r.wall_contacts), double(r.active_contacts),
                 r.max_overlap, m.inertial_number, a.a_c, a.a_n, a.a_t, a.theta_c, a.theta_n, a.theta_t,
                 a.harmonic_q_over_p(), af.a_c, af.a_n, af.a_t, a.mean_fn, kinetic, a.exact.a_c, a.exact.a_n,
                 a.exact.a_t, a.exact.harmonic_q_over_p(), b.inv.q_over_p, b.inv.p, b.inv.q, b.solid_fraction,
                 b.stress.xx, b.stress.xy, b.stress.yx, b.stress.yy, b.inv.angle, b.z.z, b.z.z_backbone,
                 b.z.floating_fraction, ba.a_c, ba.a_n, ba.a_t, ba.theta_c, ba.harmonic_q_over_p(), ba.exact.a_c,
                 ba.exact.a_n, ba.exact.a_t, ba.exact.harmonic_q_over_p(), double(b.particles),
                 double(b.forces.size())});
    }

private:
    long every_;
    double bulk_margin_;
    std::map<std::string, std::vector<double>>& series_;
    gouge::CsvWriter& csv_;
    gouge::ForcePdf &pdf_, &bulk_pdf_;
    gouge::HeightProfiles& profiles_;
};

}  // namespace gouge_shear
