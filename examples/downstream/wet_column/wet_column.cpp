// A column of wet grains on a floor, released under gravity: with no cohesion
// it collapses into a heap; with capillary bridges of force f_c it stands.
// Written against the installed gouge package, with a contact law of its own
// (capillary_coulomb.hpp) plugged into gouge's unchanged MoreauJean stepper.
//
// The column is n_x n_y disks (diameters uniform in [0.8, 1.2] d) settled dry
// in a strip n_x d wide that is periodic while they settle, then released.
// The Bond number Bo = f_c / (m g), m the mass of a grain of diameter d, sets
// the cohesion (Richefeu, El Youssoufi & Radjai, Phys. Rev. E 73, 051304,
// 2006). Every case starts from the same column and runs for the same time;
// the program reports the final height and width of the deposit against the
// column's, and writes each deposit's grains for a picture.
//
// Units: d = 1, g = 1, grain density 1; time in √(d/g).
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include <gouge/gouge.hpp>

#include "capillary_coulomb.hpp"

namespace {

using Cell = gouge::System<gouge::Disk>;
using Stepper = gouge::MoreauJean<gouge::Disk, wet::CapillaryCoulomb, wet::CapillaryCoulomb>;

struct Options {
    int columns = 6, rows = 24;      // n_x, n_y
    std::vector<double> bond{0, 1, 20};  // Bo = f_c / (m g)
    double mu_s = 0.4;
    double rupture = 0.05;           // δ / d
    double time = 30.0;              // / √(d/g)
    double dt = 5e-3;                // / √(d/g)
    std::uint64_t seed = 1;
    std::string out = "wet-column";
};

struct Deposit {
    double height = 0.0, width = 0.0, kinetic = 0.0;
};
Deposit deposit_of(const Cell& c) {
    Deposit d;
    double lo = INFINITY, hi = -INFINITY, mass = 0.0;
    for (std::size_t i = 0; i < c.particle_count(); ++i) {
        const auto& p = c.pose[i].x;
        const double r = c.shape[i].radius;
        d.height = std::max(d.height, p.y() + r);
        lo = std::min(lo, p.x() - r);
        hi = std::max(hi, p.x() + r);
        const auto& v = c.motion[i];
        d.kinetic += 0.5 * c.mass[i] * (v.vx * v.vx + v.vy * v.vy);
        mass += c.mass[i];
    }
    d.width = hi - lo;
    d.kinetic /= mass;
    return d;
}

/// The column: a random loose placement of n_x n_y grains in a strip of
/// width n_x d, periodic in x while it settles dry under gravity (its images
/// hold its sides), then released: no longer periodic.
Cell column(const Options& o, const gouge::StepSettings& st) {
    std::mt19937_64 rng(o.seed);
    std::uniform_real_distribution<double> diameter(0.8, 1.2);
    std::vector<double> d(static_cast<std::size_t>(o.columns * o.rows));
    for (double& x : d) x = diameter(rng);
    double height = 0.0;
    const auto centre = gouge::random_placement(d, o.columns, 0.5, rng, height);
    Cell c;
    c.box.width = o.columns;
    for (std::size_t k = 0; k < d.size(); ++k) c.add_particle(gouge::Disk{0.5 * d[k]}, gouge::Pose{centre[k], 0.0});
    c.add_wall(gouge::HorizontalWall{0.0, 1.0, 0.0});
    c.gravity = {0.0, -1.0};
    Stepper dry(wet::CapillaryCoulomb(o.mu_s, 0.0), wet::CapillaryCoulomb(o.mu_s, 0.0), st);
    for (int k = 0; k < 100000; ++k) {
        dry.step(c);
        if (k > 1000 && deposit_of(c).kinetic < 1e-9) break;
    }
    c.box.width = std::numeric_limits<double>::infinity();
    for (auto& m : c.motion) m.vx = m.vy = m.w = 0.0;
    return c;
}

}  // namespace

int main(int argc, char** argv) {
    Options o;
    CLI::App app{"A column of wet grains released under gravity (gouge downstream example with its own law)"};
    app.add_option("--columns", o.columns, "grains across the column")->check(CLI::Range(1, 200));
    app.add_option("--rows", o.rows, "grains up the column")->check(CLI::Range(1, 500));
    app.add_option("--bond", o.bond, "Bond numbers f_c / (m g), comma-separated")->check(CLI::Range(0.0, 1e6))->delimiter(',');
    app.add_option("--mu-s", o.mu_s, "grain friction")->check(CLI::Range(0.0, 10.0));
    app.add_option("--rupture", o.rupture, "rupture distance of a bridge / d (at most the alert distance 0.05)")
        ->check(CLI::Range(0.0, 0.05));
    app.add_option("--time", o.time, "time / sqrt(d/g)")->check(CLI::Range(0.01, 1e6));
    app.add_option("--dt", o.dt, "time step / sqrt(d/g)")->check(CLI::Range(1e-5, 0.05));
    app.add_option("--seed", o.seed, "random seed");
    app.add_option("--out", o.out, "output directory");
    CLI11_PARSE(app, argc, argv);
    try {
        gouge::StepSettings st;
        st.dt = o.dt;
        st.alert = 0.05;
        st.nlgs.max_iterations = 4000;
        std::filesystem::create_directories(o.out);
        std::ofstream summary(o.out + "/summary.csv");
        summary << "bond,height_over_initial,width_over_initial,translational_kinetic_per_mass,iterations_per_step\n";
        const Cell start = column(o, st);
        const Deposit initial = deposit_of(start);
        std::printf("column: %zu grains, %.2f d wide, %.2f d high\n", start.particle_count(), initial.width, initial.height);
        const double grain_mass = 0.25 * M_PI;  // a grain of diameter d, density 1
        for (double bo : o.bond) {
            Cell c = start;
            Stepper stepper(wet::CapillaryCoulomb(o.mu_s, bo * grain_mass, o.rupture),
                            wet::CapillaryCoulomb(o.mu_s, bo * grain_mass, o.rupture), st);
            const int steps = static_cast<int>(std::lround(o.time / o.dt));
            double iterations = 0.0;
            for (int k = 0; k < steps; ++k) iterations += stepper.step(c).solve.iterations;
            const Deposit d = deposit_of(c);
            summary << bo << ',' << d.height / initial.height << ',' << d.width / initial.width << ',' << d.kinetic
                    << ',' << iterations / steps << '\n';
            std::printf("Bo %6.2f: height %.3f and width %.3f of the column's, translational kinetic energy per mass %.1e g d, "
                        "%.0f it/step\n",
                        bo, d.height / initial.height, d.width / initial.width, d.kinetic, iterations / steps);
            std::fflush(stdout);
            char name[64];
            std::snprintf(name, sizeof name, "/grains_bo%g.csv", bo);
            std::ofstream grains(o.out + name);
            grains << "x,y,radius\n";
            for (std::size_t i = 0; i < c.particle_count(); ++i)
                grains << c.pose[i].x.x() << ',' << c.pose[i].x.y() << ',' << c.shape[i].radius << '\n';
        }
    } catch (const gouge::Error& e) {
        std::fprintf(stderr, "wet-column: error: %s\n", e.what());
        return 1;
    }
    return 0;
}
