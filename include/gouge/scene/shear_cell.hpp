#pragma once
// The simple-shear cell of the study (docs/method.md, "The shear cell"): periodic in x, a fixed
// rough bottom wall, a rough top wall driven at constant horizontal velocity V
// and loaded by a constant confining force σ_n L (its height is a degree of
// freedom with mass M). Rough walls: particle–wall contacts obey a rolling
// friction law with very large coefficients, so that a touching particle can
// neither slide nor roll on a wall. Gravity is zero.
//
// This header prepares and drives the cell; what is measured of it is
// cell_measures.hpp, its checkpoint shear_cell_checkpoint.hpp, its state hash
// state_hash.hpp.
//
// Preparation: random sequential placement at a loose solid fraction, then
// compaction by the top wall under σ_n with frictionless particles (so that
// the packing is dense and isotropic), until the particles are at rest.
// Shear: V = γ̇ H with γ̇ = I / (d √(ρ/σ_n)) from the target inertial number I.
//
// With `lees_edwards` the cell has no walls: it is periodic in y too, its
// image rows slide at V = γ̇ H (Lees & Edwards 1972) and its height H is the
// degree of freedom of mass M loaded by σ_n L (core/lees_edwards.hpp): the same
// particles, laws, solver and analysis in homogeneous shear, the scene that
// bulk rheology needs.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "gouge/core/hash.hpp"
#include "gouge/collide/polygon_polygon.hpp"
#include "gouge/law/coulomb.hpp"
#include "gouge/law/rolling_friction.hpp"
#include "gouge/law/rough_wall.hpp"
#include "gouge/scene/packing.hpp"
#include "gouge/scene/size_distribution.hpp"
#include "gouge/solver/moreau_jean.hpp"

namespace gouge {

/// ε of the shear's test per contact (ShearCellSettings::overlap_per_step) for polygons: with the
/// narrow phase's far clipped end it lowers the largest overlap of squares (1000, Lees–Edwards) from
/// 1.63-3.78 % to 1.06-1.44 % of d, for 1.6-1.8 times the updates, and of the study's triangles,
/// pentagons and hexagons (500, walls) from 1.6-2.9 % to 0.9-1.5 %; octagons and rounder polygons
/// change little, at 0.93-1.00 times the updates (docs/performance.md, "The far end and the test
/// per contact together").
inline constexpr double polygon_overlap_per_step = 5e-4;

/// ε when ShearCellSettings::overlap_per_step is unset: polygon_overlap_per_step for polygons, 0
/// (off) for disks, whose largest overlap stays below 1 % of d without it.
constexpr double default_overlap_per_step(bool polygons) { return polygons ? polygon_overlap_per_step : 0.0; }
/// The same for a shape policy (a polygon has `sides`).
template <class S>
constexpr double default_overlap_per_step() {
    return default_overlap_per_step(requires { S::sides; });
}

/// Parameters of a shear-cell run, in units of the nominal diameter d,
/// the density ρ and the confining stress σ_n (time unit d √(ρ/σ_n)).
struct ShearCellSettings {
    std::size_t particles = 1000;    ///< N
    double d_min = 0.6;              ///< smallest diameter / d
    double d_max = 2.4;              ///< largest diameter / d
    double width = 0.0;              ///< L / d; 0: a square cell at the dense solid fraction
    double pressure = 1.0;           ///< σ_n
    double density = 1.0;            ///< ρ
    double inertial_number = 1e-3;   ///< target I = γ̇ d √(ρ/σ_n)
    double strain = 2.0;             ///< total shear strain γ
    double strain_per_step = 2e-4;   ///< Δγ per step (sets h = Δγ / γ̇) when dt is 0
    double dt = 0.0;                 ///< time step; 0: from strain_per_step
    double theta = StepSettings{}.theta;  ///< θ of the Moreau–Jean scheme
    double overlap_correction = default_overlap_correction;  ///< β: overlaps enter the gap term as β g/h (1: g/h,
                                       ///< pushed apart in one step; 0 lets them drift, 10-25 % of d for triangles and squares at γ = 2)
    double alert = 0.02;             ///< alert distance / d
    double alert_sweep = 1.0;        ///< k of the shear's swept alert (StepSettings::alert_sweep; the compaction: 0;
                                     ///< 1 with redetect 2 keeps the largest overlap of disks and octagons below 1 % of d
                                     ///< at the default step, docs/performance.md, "Contacts that close within a step")
    int redetect = 2;                ///< the shear's redetections a step (StepSettings::redetect; the compaction: 0;
                                     ///< 0 when alert_sweep is 0)
    double tolerance = NlgsSettings{}.tolerance;  ///< NLGS tolerance (quad norm)
    int max_iterations = 2000;       ///< NLGS iteration cap
    bool conjugate_gradient = false;  ///< NNCG-accelerated NLGS (solver/nlgs.hpp; serial, contact order)
    double relaxation = NlgsSettings{}.relaxation;  ///< ω of the shear's relaxed NLGS updates (solver/nlgs.hpp; the compaction: 1)
    int skip_open = 0;  ///< about the longest run of sweeps an open contact sits out in the shear (0: off, the
                        ///< default, docs/performance.md, "Skipping open contacts"; the compaction: 0)
    int check_every = NlgsSettings{}.check_every;  ///< the shear's NLGS tests its tolerance on the last two sweeps
                                                   ///< of every this many (solver/nlgs.hpp; the compaction: every sweep)
    std::optional<double> overlap_per_step;  ///< ε > 0: the shear's NLGS also sweeps until no contact's own update
                                             ///< raises its normal velocity by ε d / h or more (NlgsSettings::normal_jump);
                                             ///< 0: off; unset: default_overlap_per_step<Shape>(); the compaction: off
    double wall_mass = 0.0;          ///< top wall mass (or the Lees–Edwards height's); 0: ρ L d (one layer of grains)
    double loose_fraction = 0.5;     ///< solid fraction of the random placement
    int compaction_max_steps = 20000;  ///< cap on compaction steps
    double compaction_tolerance = 0.0;  ///< NLGS tolerance of the compaction; 0: `tolerance`
    std::uint64_t seed = 1;          ///< random seed
    int threads = 1;                 ///< NLGS threads of the shear (the compaction is serial)
    int max_strips = StepSettings{}.max_strips;  ///< at most this many strips of the NLGS sweep (a multiple of 4 in 4..64)
    bool lees_edwards = false;       ///< a wall-free Lees–Edwards cell instead of rough walls

    /// Throws gouge::Error naming the first invalid setting.
    void validate() const {
        require(particles >= 2, "shear cell: need at least 2 particles");
        require(d_min > 0.0 && d_max >= d_min, "shear cell: need 0 < dmin <= dmax");
        require(width == 0.0 || width > 2.0 * (d_max + alert), "shear cell: the width must exceed 2 (dmax + alert)");
        require(pressure > 0.0 && std::isfinite(pressure), "shear cell: the pressure must be positive");
        require(density > 0.0 && std::isfinite(density), "shear cell: the density must be positive");
        require(inertial_number > 0.0 && inertial_number <= 1.0, "shear cell: the inertial number must lie in (0, 1]");
        require(strain > 0.0 && std::isfinite(strain), "shear cell: the strain must be positive");
        require(dt >= 0.0 && std::isfinite(dt), "shear cell: dt must be >= 0 (0: automatic)");
        require(strain_per_step > 0.0, "shear cell: the strain per step must be positive");
        require(wall_mass >= 0.0, "shear cell: the wall mass must be >= 0 (0: automatic)");
        require(loose_fraction > 0.05 && loose_fraction < 0.6, "shear cell: the loose fraction must lie in (0.05, 0.6)");
        require(overlap_correction >= 0.0 && overlap_correction <= 1.0, "shear cell: the overlap correction must lie in [0, 1]");
        require(relaxation > 0.0 && relaxation < 2.0, "shear cell: the relaxation must lie in (0, 2)");
        require(skip_open >= 0 && skip_open <= 4096, "shear cell: skip-open must lie in 0..4096");
        require(check_every >= 1 && check_every <= 64, "shear cell: check-every must lie in 1..64");
        require(!overlap_per_step || (*overlap_per_step >= 0.0 && *overlap_per_step <= 1.0),
                "shear cell: overlap-per-step must lie in [0, 1]");
        require(alert_sweep >= 0.0 && alert_sweep <= 100.0, "shear cell: the alert sweep must lie in [0, 100]");
        require(redetect >= 0 && redetect <= 16, "shear cell: redetect must lie in 0..16");
        require(max_strips >= 4 && max_strips <= 64 && max_strips % 4 == 0,
                "shear cell: max-strips must be a multiple of 4 in 4..64");
    }
};

/// What one shear step reports: the strain, time and thickness after it and
/// the solver's report. The analysis of the state (stress, ν, z, …) is not
/// computed here: an observer that samples calls measure(cell)
/// (cell_measures.hpp).
struct CellSample {
    double strain = 0.0, time = 0.0;
    double thickness = 0.0;  ///< H
    StepReport report;       ///< the step's solver report
};

/// A sheared packing of shapes S whose particle contacts follow PairLaw.
/// S must provide S::from_diameter(d).
template <Shape S, ContactLaw PairLaw>
class ShearCell {
public:
    using Stepper = MoreauJean<S, PairLaw, RoughWall>;

    /// Builds the loose packing (no stepping yet).
    ShearCell(const ShearCellSettings& s, PairLaw law) : s_(s), law_(law), rng_(s.seed) {
        s_.validate();
        const UniformByVolumeFraction sizes(s_.d_min, s_.d_max);
        mean_diameter_ = sizes.number_mean();
        std::vector<double> d(s_.particles);
        for (double& x : d) x = sizes(rng_);
        double area = 0.0;
        for (double x : d) area += S::from_diameter(x).area();
        particle_area_ = area;
        width_ = s_.width > 0.0 ? s_.width : std::max(std::sqrt(area / 0.82), 2.05 * (s_.d_max + s_.alert));
        require(width_ > 2.0 * (*std::max_element(d.begin(), d.end()) + s_.alert),
                "shear cell: too few particles for a cell this polydisperse (width < 2 dmax)");
        double height = 0.0;
        const auto centre = random_placement(d, width_, s_.loose_fraction, rng_, height);
        sys_.box = PeriodicBox{width_};
        std::uniform_real_distribution<double> angle(0.0, 2.0 * M_PI);
        for (std::size_t k = 0; k < d.size(); ++k)
            sys_.add_particle(S::from_diameter(d[k]), Pose{centre[k], angle(rng_)}, s_.density);
        wall_mass_ = s_.wall_mass > 0.0 ? s_.wall_mass : s_.density * width_ * 1.0;
        if (s_.lees_edwards) {  // the placement keeps every disk r from y = 0 and y = H: no overlap across
            sys_.add_lees_edwards(height, 0.0, wall_mass_, -s_.pressure * width_);
        } else {
            sys_.add_wall(HorizontalWall{0.0, 1.0, 0.0});
            sys_.add_wall(HorizontalWall{height, -1.0, 0.0}, {0.0, 0.0}, wall_mass_, {0.0, -s_.pressure * width_});
        }
        const double gamma_rate = s_.inertial_number / (mean_diameter_ * std::sqrt(s_.density / s_.pressure));
        shear_rate_ = gamma_rate;
        dt_ = s_.dt > 0.0 ? s_.dt : s_.strain_per_step / gamma_rate;
    }

    /// Time step of the compaction, in units of d √(ρ/σ_n).
    static constexpr double compaction_dt = 0.25;

    /// Compacts the packing under σ_n with frictionless particles (and the
    /// gap term g/h, which removes any overlap) until the mean thickness over
    /// 200 steps changes by less than 1e-4 H from one such window to the next,
    /// or the step cap. The falling wall is
    /// capped at a quarter of a (5× wider) alert distance per step, so that no
    /// contact is missed. `progress(step, thickness)` is called every 200
    /// steps; `keep_going()`, if given, before every step: false stops the
    /// compaction there (compacted() stays false; a Ctrl-C of a long
    /// preparation). Returns the steps made.
    int compact(const std::function<void(int, double)>& progress = {},
                const std::function<bool()>& keep_going = {}) {
        // the shared settings only: the same packing whatever the shear's relaxation, skipping,
        // convergence test, swept alert, redetection or test per contact (their plain defaults)
        StepSettings st = shared_step_settings();
        st.threads = 1;
        st.overlap_correction = 1.0;  // overlaps of the loose packing pushed apart at once
        st.alert = std::max(5.0 * s_.alert, 0.2);  // the wall falls a quarter of it per step
        st.dt = compaction_dt * std::sqrt(s_.density / s_.pressure);  // independent of the shear's h
        st.nlgs.tolerance = s_.compaction_tolerance > 0.0 ? s_.compaction_tolerance : s_.tolerance;
        MoreauJean<S, Coulomb, RoughWall> stepper(Coulomb(0.0), RoughWall{}, st);
        const double v_cap = 0.25 * st.alert / st.dt;
        double window_sum = 0.0, previous_mean = -1.0;
        int k = 0;
        compacted_ = false;
        for (; k < s_.compaction_max_steps; ++k) {
            if (keep_going && !keep_going()) break;
            initial_overlap_ = stepper.step(sys_).max_overlap;
            BodyMotion& top = sys_.motion[top_body()];
            top.vy = std::max(top.vy, -v_cap);  // a falling wall must not outrun the alert distance
            if (progress && k % 200 == 0) progress(k, thickness());
            window_sum += thickness();
            if (k % 200 == 199) {
                const double mean = window_sum / 200.0;
                window_sum = 0.0;
                if (previous_mean > 0.0 && std::abs(mean - previous_mean) < 1e-4 * mean) {
                    compacted_ = true;
                    ++k;
                    break;
                }
                previous_mean = mean;
            }
        }
        return k;
    }

    /// Starts shearing: top wall at V = γ̇ H, particles on the linear profile.
    void start_shear() {
        stepper_.emplace(law_, RoughWall{}, step_settings());
        const double H = thickness();
        const double V = shear_rate_ * H;
        // the linear profile, from the bottom wall up (Lees–Edwards: about the middle, no net momentum)
        const double y_rest = sys_.lees_edwards ? 0.5 * H : sys_.wall[0].y;
        for (std::size_t i = 0; i < sys_.particle_count(); ++i) {
            sys_.motion[i].vx = V * (sys_.pose[i].x.y() - y_rest) / H;
            sys_.motion[i].vy = 0.0;
            sys_.motion[i].w = -0.5 * shear_rate_;
        }
        sys_.motion[top_body()].vx = V;
        sys_.motion[top_body()].vy = 0.0;
        if (sys_.lees_edwards) {
            sys_.lees_edwards->shift = 0.0;
            sys_.lees_edwards->displacement = 0.0;
            sys_.lees_edwards->shear_rate = shear_rate_;
        } else {
            sys_.wall[1].shift = 0.0;
        }
        time_ = 0.0;
    }

    /// One shear step and what it reports.
    CellSample step() {
        CellSample c;
        c.report = stepper_->step(sys_);
        time_ += dt_;
        c.time = time_;
        c.thickness = thickness();
        c.strain = strain();
        return c;
    }

    /// Shears until γ reaches `strain` (or `keep_going()` turns false), calling
    /// every observer as observer(sample, *this) after each step: the analysis
    /// functors and writers of a run, which measure(*this) when they sample.
    /// Returns the steps made.
    template <class KeepGoing, class... Observers>
    long shear_to(double strain, KeepGoing&& keep_going, Observers&&... observers) {
        long steps = 0;
        while (this->strain() < strain && keep_going()) {
            [[maybe_unused]] const CellSample c = step();
            ++steps;
            (observers(c, *this), ...);
        }
        return steps;
    }

    /// γ = Δx / H.
    [[nodiscard]] double strain() const {
        return (sys_.lees_edwards ? sys_.lees_edwards->displacement : sys_.wall[1].shift) / thickness();
    }
    /// H, the distance between the walls (or the Lees–Edwards period in y).
    [[nodiscard]] double thickness() const {
        return sys_.lees_edwards ? sys_.lees_edwards->height : sys_.wall[1].y - sys_.wall[0].y;
    }
    /// y of the cell's bottom (the bottom wall, or 0).
    [[nodiscard]] double bottom() const { return sys_.lees_edwards ? 0.0 : sys_.wall[0].y; }
    /// Whether the cell is a wall-free Lees–Edwards cell.
    [[nodiscard]] bool lees_edwards() const { return sys_.lees_edwards.has_value(); }
    /// L.
    [[nodiscard]] double width() const { return width_; }
    /// The time step h.
    [[nodiscard]] double dt() const { return dt_; }
    /// γ̇ imposed (the target; in the wall cell the wall keeps V = γ̇ H₀ as H dilates).
    [[nodiscard]] double shear_rate() const { return shear_rate_; }
    /// The x velocity V of the top wall (or of the Lees–Edwards images above).
    [[nodiscard]] double top_velocity() const { return sys_.motion[top_body()].vx; }
    /// Number mean of the diameters' distribution.
    [[nodiscard]] double mean_diameter() const { return mean_diameter_; }
    /// The top wall's mass M.
    [[nodiscard]] double wall_mass() const { return wall_mass_; }
    /// Largest overlap at the end of the compaction (the initial packing's).
    [[nodiscard]] double initial_overlap() const { return initial_overlap_; }
    /// Whether the compaction reached rest before its cap.
    [[nodiscard]] bool compacted() const { return compacted_; }
    /// Whether start_shear() has been called (the shear's stepper exists).
    [[nodiscard]] bool shearing() const { return stepper_.has_value(); }
    /// Time since the start of the shear.
    [[nodiscard]] double time() const { return time_; }
    /// Solid fraction now.
    [[nodiscard]] double solid_fraction() const { return particle_area_ / (width_ * thickness()); }
    /// The bodies.
    [[nodiscard]] const System<S>& system() const { return sys_; }
    /// The shear stepper (after start_shear).
    [[nodiscard]] const Stepper& stepper() const { return *stepper_; }
    /// The settings.
    [[nodiscard]] const ShearCellSettings& settings() const { return s_; }
    /// The shear's ε of the test per contact: the setting, or the shape's default when it is unset.
    [[nodiscard]] double overlap_per_step() const { return s_.overlap_per_step.value_or(default_overlap_per_step<S>()); }
    /// Switches the NNCG acceleration of the shear's NLGS on or off (after start_shear).
    void set_conjugate_gradient(bool on) {
        require(stepper_.has_value(), "shear cell: set_conjugate_gradient needs start_shear first");
        s_.conjugate_gradient = on;
        stepper_->set_nlgs(step_settings().nlgs);
    }
    /// Sets the NLGS threads of the shear (after start_shear; the trajectory does not depend on them).
    void set_threads(int threads) {
        require(stepper_.has_value(), "shear cell: set_threads needs start_shear first");
        require(threads >= 1 && threads <= 256, "shear cell: threads must lie in 1..256");
        s_.threads = threads;
        stepper_->set_threads(threads);
    }
    /// Sets the longest run of sweeps an open contact sits out in the shear's NLGS (0: off; after start_shear).
    void set_skip_open(int longest) {
        require(stepper_.has_value(), "shear cell: set_skip_open needs start_shear first");
        require(longest >= 0 && longest <= 4096, "shear cell: skip-open must lie in 0..4096");
        s_.skip_open = longest;
        stepper_->set_nlgs(step_settings().nlgs);
    }
    /// The particles' contact law (its coefficients are the run's).
    [[nodiscard]] const PairLaw& law() const { return law_; }

private:
    template <class Archive, Shape S2, ContactLaw L2>
    friend void save_checkpoint(Archive&, const ShearCell<S2, L2>&);
    template <class Archive, Shape S2, ContactLaw L2>
    friend void load_checkpoint(Archive&, ShearCell<S2, L2>&);

    // The body driven at V and loaded by σ_n L: the top wall, or the Lees–Edwards height.
    [[nodiscard]] std::uint32_t top_body() const {
        return sys_.lees_edwards ? sys_.lees_edwards->body : sys_.wall_body(1);
    }
    std::uint64_t radius_hash() const {
        std::uint64_t h = fnv1a_basis;
        for (const auto& sh : sys_.shape) h = fnv1a(&sh.radius, sizeof sh.radius, h);
        return h;
    }
    // The settings the compaction starts from too; the shear's own options keep their
    // StepSettings defaults here.
    StepSettings shared_step_settings() const {
        StepSettings st;
        st.dt = dt_;
        st.theta = s_.theta;
        st.overlap_correction = s_.overlap_correction;
        st.threads = s_.threads;
        st.max_strips = s_.max_strips;
        st.alert = s_.alert;
        st.nlgs.tolerance = s_.tolerance;
        st.nlgs.max_iterations = s_.max_iterations;
        st.nlgs.conjugate_gradient = s_.conjugate_gradient;
        return st;
    }
    // The shear's: the shared settings and the shear's own options.
    StepSettings step_settings() const {
        StepSettings st = shared_step_settings();
        st.alert_sweep = s_.alert_sweep;
        st.redetect = s_.alert_sweep > 0.0 ? s_.redetect : 0;  // the fixed alert finds nothing new
        st.nlgs.relaxation = s_.relaxation;
        st.nlgs.skip_open = s_.skip_open;
        st.nlgs.check_every = s_.check_every;
        const double eps = overlap_per_step();
        st.nlgs.normal_jump = eps > 0.0 ? eps / dt_ : 0.0;  // lengths in d
        return st;
    }

    ShearCellSettings s_;
    PairLaw law_;
    std::mt19937_64 rng_;
    System<S> sys_;
    std::optional<Stepper> stepper_;
    double mean_diameter_ = 1.0, particle_area_ = 0.0, width_ = 0.0, wall_mass_ = 0.0;
    double shear_rate_ = 0.0, dt_ = 0.0, time_ = 0.0, initial_overlap_ = 0.0;
    bool compacted_ = false;
};

}  // namespace gouge
