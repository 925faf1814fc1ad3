// A granular layer flowing down a rough inclined plane, written against the
// installed gouge package only (find_package(gouge)): a scene the library
// does not ship, built from its System, MoreauJean stepper, laws and analysis.
//
// The experiment (Pouliquen, Phys. Fluids 11, 542, 1999; GDR MiDi, Eur. Phys.
// J. E 14, 341, 2004, Sect. 4): a layer of thickness H on a rough base,
// periodic along the slope x, gravity g (sin θ, −cos θ), a free surface. A
// layer flows steadily for θ above θ_stop(H) and stops below it; θ_stop falls
// with H towards θ₁, tan θ₁ = μ(I → 0), the quasi-static friction of the same
// grains in plane shear. Since a layer at rest starts to flow only at a larger
// θ_start (hysteresis), θ_stop is measured from a flowing layer: the layer
// settles, flows at `--launch-angle`, and is then run at each angle of
// `--angles` from that flowing state.
//
// Momentum balance along the slope: in a steady (or resting) uniform layer
// the base carries the whole weight, so the time-averaged ratio of the base's
// tangential to normal reaction equals tan θ exactly; the program reports it
// with its standard error as a check of the solve.
//
// Units: the mean diameter's scale d = 1 (the study's diameters on [0.6, 2.4]
// d, uniform by area), g = 1, grain density 1; time in √(d/g).
#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include <gouge/gouge.hpp>

namespace {

using Cell = gouge::System<gouge::Disk>;
using Stepper = gouge::MoreauJean<gouge::Disk, gouge::Coulomb, gouge::RoughWall>;

struct Options {
    double width = 40.0;        // period L along the slope / d
    double thickness = 20.0;    // H / d at rest
    std::vector<double> angles{14, 16, 18, 20, 22};  // θ / degrees
    double launch_angle = 24.0;  // θ of the flowing state every angle starts from
    double launch_time = 40.0;   // / √(d/g)
    double time = 60.0;          // per angle / √(d/g)
    double dt = 5e-3;            // / √(d/g)
    double mu_s = 0.4;           // grain friction
    double tolerance = 1.666e-4;
    std::uint64_t seed = 1;
    std::string out = "inclined-plane";
};

/// The mass-weighted mean x velocity and kinetic energy per unit mass.
struct Motion {
    double vx = 0.0, kinetic = 0.0;
};
Motion motion_of(const Cell& c) {
    Motion m;
    double mass = 0.0;
    for (std::size_t i = 0; i < c.particle_count(); ++i) {
        const auto& b = c.motion[i];
        m.vx += c.mass[i] * b.vx;
        m.kinetic += 0.5 * c.mass[i] * (b.vx * b.vx + b.vy * b.vy + b.w * b.w / b.inv_inertia / c.mass[i]);
        mass += c.mass[i];
    }
    m.vx /= mass;
    m.kinetic /= mass;
    return m;
}

/// The base's reaction on the grains (forces = impulses / h): (F_x, F_y).
gouge::Vec2 base_reaction(const Stepper& s) {
    gouge::Vec2 f(0.0, 0.0);
    for (const auto& r : s.wall_contacts().rows) f += gouge::contact_force(r, s.settings().dt);
    return f;
}

/// The settled layer: random placement above the base, then gravity normal
/// to the base until the grains are at rest.
Cell settled_layer(const Options& o, const gouge::StepSettings& st) {
    const gouge::UniformByVolumeFraction sizes(0.6, 2.4);
    const double grain_area = 0.25 * M_PI * sizes.mean_square();
    const auto n = static_cast<std::size_t>(std::lround(o.thickness * o.width * 0.80 / grain_area));
    std::mt19937_64 rng(o.seed);
    std::vector<double> d(n);
    for (double& x : d) x = sizes(rng);
    double height = 0.0;
    const auto centre = gouge::random_placement(d, o.width, 0.5, rng, height);
    Cell c;
    c.box.width = o.width;
    for (std::size_t k = 0; k < n; ++k) c.add_particle(gouge::Disk{0.5 * d[k]}, gouge::Pose{centre[k], 0.0});
    c.add_wall(gouge::HorizontalWall{0.0, 1.0, 0.0});
    c.gravity = {0.0, -1.0};
    Stepper s(gouge::Coulomb(o.mu_s), gouge::RoughWall{}, st);
    for (int k = 0; k < 200000; ++k) {
        s.step(c);
        if (k > 1000 && motion_of(c).kinetic < 1e-8) {
            std::printf("settled: %zu grains after t = %.1f\n", n, (k + 1) * st.dt);
            return c;
        }
    }
    throw gouge::Error("inclined plane: the layer did not settle");
}

void set_slope(Cell& c, double degrees) {
    const double a = degrees * M_PI / 180.0;
    c.gravity = {std::sin(a), -std::cos(a)};
}

/// One angle run from the flowing state `start`: its time series and, over
/// the second half, the velocity and solid-fraction profiles and the base's
/// reaction ratio with its standard error.
void run_angle(const Options& o, const gouge::StepSettings& st, Cell c, double degrees, std::ofstream& series,
               std::ofstream& profiles, std::ofstream& summary) {
    set_slope(c, degrees);
    Stepper s(gouge::Coulomb(o.mu_s), gouge::RoughWall{}, st);
    const int steps = static_cast<int>(std::lround(o.time / st.dt));
    const double bin = 1.0;  // profile bins of one d
    std::vector<double> mom, mass, area;  // per bin of height, grown to the layer's top
    std::vector<double> ratio;
    double iterations = 0.0, max_overlap = 0.0, top = 0.0;
    int samples = 0;
    for (int k = 0; k < steps; ++k) {
        const auto rep = s.step(c);
        iterations += rep.solve.iterations;
        max_overlap = std::max(max_overlap, rep.max_overlap);
        if (k % 20 != 19) continue;
        const Motion m = motion_of(c);
        const gouge::Vec2 f = base_reaction(s);
        series << degrees << ',' << (k + 1) * st.dt << ',' << m.vx << ',' << m.kinetic << ',' << -f.x() / f.y() << '\n';
        if (k < steps / 2) continue;
        ratio.push_back(-f.x() / f.y());
        for (std::size_t i = 0; i < c.particle_count(); ++i) {
            const auto b = static_cast<std::size_t>(std::max(0.0, c.pose[i].x.y() / bin));
            if (b >= mom.size()) mom.resize(b + 1, 0.0), mass.resize(b + 1, 0.0), area.resize(b + 1, 0.0);
            mom[b] += c.mass[i] * c.motion[i].vx;
            mass[b] += c.mass[i];
            area[b] += c.shape[i].area();  // by centre: a grain counts in the bin of its centre
            top = std::max(top, c.pose[i].x.y());
        }
        ++samples;
    }
    const Motion end = motion_of(c);
    const bool stopped = end.kinetic < 1e-6;
    const auto r = gouge::block_average(ratio);
    double surface = 0.0;
    for (std::size_t b = 0; b < mom.size(); ++b) {
        if (mass[b] == 0.0) continue;
        const double y = (static_cast<double>(b) + 0.5) * bin;
        const double nu = area[b] / (samples * bin * o.width);
        profiles << degrees << ',' << y << ',' << mom[b] / mass[b] << ',' << nu << '\n';
        if (nu > 0.4) surface = mom[b] / mass[b];  // the topmost dense bin
    }
    summary << degrees << ',' << std::tan(degrees * M_PI / 180.0) << ',' << (stopped ? "stopped" : "flowing") << ','
            << end.vx << ',' << surface << ',' << r.mean << ',' << r.sem << ',' << iterations / steps << ','
            << max_overlap << '\n';
    std::printf("theta %5.1f deg: %s, mean velocity %.4f, base ratio %.4f +- %.4f (tan theta %.4f), %.0f it/step, "
                "largest overlap %.1e d\n",
                degrees, stopped ? "stopped" : "flowing", end.vx, r.mean, r.sem, std::tan(degrees * M_PI / 180.0),
                iterations / steps, max_overlap);
    std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
    Options o;
    CLI::App app{"A granular layer on a rough inclined plane (gouge downstream example)"};
    app.add_option("--width", o.width, "period along the slope / d")->check(CLI::Range(8.0, 1000.0));
    app.add_option("--thickness", o.thickness, "layer thickness at rest / d")->check(CLI::Range(2.0, 200.0));
    app.add_option("--angles", o.angles, "slope angles / degrees")->check(CLI::Range(0.0, 60.0))->delimiter(',');
    app.add_option("--launch-angle", o.launch_angle, "angle of the flowing start / degrees")->check(CLI::Range(0.0, 60.0));
    app.add_option("--launch-time", o.launch_time, "time at the launch angle / sqrt(d/g)")->check(CLI::Range(0.0, 1e6));
    app.add_option("--time", o.time, "time per angle / sqrt(d/g)")->check(CLI::Range(0.01, 1e6));
    app.add_option("--dt", o.dt, "time step / sqrt(d/g)")->check(CLI::Range(1e-5, 0.1));
    app.add_option("--mu-s", o.mu_s, "grain friction")->check(CLI::Range(0.0, 10.0));
    app.add_option("--tol", o.tolerance, "NLGS tolerance")->check(CLI::Range(1e-8, 1.0));
    app.add_option("--seed", o.seed, "random seed");
    app.add_option("--out", o.out, "output directory");
    CLI11_PARSE(app, argc, argv);
    try {
        gouge::StepSettings st;
        st.dt = o.dt;
        st.alert = 0.05;
        st.nlgs.tolerance = o.tolerance;
        st.nlgs.max_iterations = 4000;
        std::filesystem::create_directories(o.out);
        Cell start = settled_layer(o, st);
        set_slope(start, o.launch_angle);
        Stepper launch(gouge::Coulomb(o.mu_s), gouge::RoughWall{}, st);
        for (int k = 0; k < static_cast<int>(std::lround(o.launch_time / o.dt)); ++k) launch.step(start);
        std::printf("launched at %.1f deg: mean velocity %.3f sqrt(gd)\n", o.launch_angle, motion_of(start).vx);
        std::ofstream series(o.out + "/series.csv"), profiles(o.out + "/profiles.csv"), summary(o.out + "/summary.csv");
        series << "angle_deg,t,mean_vx,kinetic_per_mass,base_ratio\n";
        profiles << "angle_deg,y,vx,solid_fraction\n";
        summary << "angle_deg,tan_angle,state,mean_vx,surface_vx,base_ratio,base_ratio_sem,iterations_per_step,"
                   "max_overlap\n";
        for (double a : o.angles) run_angle(o, st, start, a, series, profiles, summary);
    } catch (const gouge::Error& e) {
        std::fprintf(stderr, "inclined-plane: error: %s\n", e.what());
        return 1;
    }
    return 0;
}
