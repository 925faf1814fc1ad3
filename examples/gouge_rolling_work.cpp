// gouge-rolling-work: the work needed to roll one particle a distance equal to
// its perimeter on a flat wall (Fig. 1 of Estrada et al. 2011). A vertical load
// N acts at the centre, sliding is prevented, and the centre is driven
// horizontally at a slow constant velocity V; the driving force is the
// horizontal reaction T that keeps the velocity constant. A driver pushes
// but never holds back, so the work is W = ∫ max(T, 0) dx (a polygon tips over
// its vertex by itself). Analytic values (R: circumradius, or disk radius):
//   disk with rolling friction (branch length = diameter): W_d = 4π μ_r R N,
//   regular polygon:                                      W_p = n_s (1 − cos(π/n_s)) R N.
// Writes T against the rotation angle (Fig. 1b) as CSV; the last line printed is JSON.
#include <cmath>
#include <iostream>
#include <numbers>

#include <fmt/format.h>

#include "gouge/gouge.hpp"
#include "common/cli.hpp"

namespace {

struct Options {
    std::string shape = "disk";
    int sides = 5;
    double mu_r = 0.05, load = 1.0, radius = 0.5, velocity = 1e-3, mu_s = 1e3;
    long long steps = 20000;
    std::string csv = "rolling_work.csv";
};

// One particle on the floor y = 0, x velocity imposed, y and rotation free.
template <class S, class WallLaw>
int roll(const Options& o, const S& shape, double theta0, WallLaw wall_law, double perimeter, double analytic,
         const std::string& label) {
    gouge::System<S> sys;
    double y0 = 0.0;
    if constexpr (std::is_same_v<S, gouge::Disk>)
        y0 = shape.radius;
    else
        y0 = shape.apothem();
    sys.add_particle(shape, gouge::Pose{{0.0, y0}, theta0});
    sys.add_wall(gouge::HorizontalWall{0.0, 1.0, 0.0});
    const double m = sys.mass[0];
    sys.gravity = {0.0, -o.load / m};
    sys.motion[0].inv_mass_x = 0.0;  // the driver imposes v_x
    sys.motion[0].vx = o.velocity;
    gouge::StepSettings st;
    st.dt = perimeter / o.velocity / static_cast<double>(o.steps);
    st.alert = 0.02 * o.radius;
    st.overlap_correction = 0.0;  // rolling at rest on the wall: no overlap to correct
    st.nlgs.tolerance = 1e-12;
    st.nlgs.max_iterations = 1000;
    gouge::MoreauJean<S, gouge::Coulomb, WallLaw> stepper(gouge::Coulomb(0.4), wall_law, st);
    gouge::CsvWriter csv(o.csv, {"x", "rotation", "T_over_N", "y"});
    double work = 0.0, x = 0.0;
    long long k = 0;
    while (x < perimeter) {
        stepper.step(sys);
        double fx = 0.0;
        for (const auto& r : stepper.wall_contacts().rows) fx += gouge::contact_force(r, st.dt).x();
        const double T = -fx;  // what the driver applies against the contact's horizontal force
        const double dx = std::min(o.velocity * st.dt, perimeter - x);
        work += std::max(T, 0.0) * dx;
        x += o.velocity * st.dt;
        if (++k % std::max(1LL, o.steps / 2000) == 0)
            csv.row({x, theta0 - sys.pose[0].theta, T / o.load, sys.pose[0].x.y()});
    }
    csv.flush();
    const double w = work / (o.radius * o.load);
    const double a = analytic / (o.radius * o.load);
    fmt::print("rolled {:.6g} (the perimeter) in {} steps; work/(R N) = {:.6g}, analytic {:.6g}\n", perimeter, k, w, a);
    fmt::print("{{\"shape\": \"{}\", {}, \"work_over_RN\": {:.10g}, \"analytic_over_RN\": {:.10g}, \"relative_error\": {:.6g}}}\n",
               o.shape, label, w, a, (w - a) / a);
    return 0;
}

template <int N>
int roll_polygon(const Options& o) {
    const gouge::RegularPolygon<N> p{o.radius};
    const double analytic = N * (1.0 - std::cos(std::numbers::pi / N)) * o.radius * o.load;
    // a side down: side 0's normal at −π/2
    const double theta0 = -0.5 * std::numbers::pi - std::numbers::pi / N;
    return roll(o, p, theta0, gouge::Coulomb(o.mu_s), p.perimeter(), analytic, fmt::format("\"sides\": {}", N));
}

#define ROLLING_SIDES 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 24, 30, 40, 60

template <int... N>
int dispatch(const Options& o, std::integer_sequence<int, N...>) {
    int rc = -1;
    ((o.sides == N ? (rc = roll_polygon<N>(o), true) : false) || ...);
    return rc;
}

}  // namespace

int main(int argc, char** argv) {
    Options o;
    CLI::App app("Work to roll a disk (rolling friction) or a regular polygon over its perimeter.",
                 "gouge-rolling-work");
    gouge_cli::configure(app, false);
    using gouge_cli::number;
    app.add_option("--shape", o.shape, "particle shape")->check(CLI::IsMember({"disk", "polygon"}));
    number(app, "sides", o.sides, "polygon sides: 3-20, 24, 30, 40 or 60", 3, 60);
    number(app, "mu-r", o.mu_r, "rolling friction of the disk", 0.0, 10.0);
    number(app, "load", o.load, "vertical load N", 1e-9, 1e9);
    number(app, "radius", o.radius, "radius (polygons: circumradius)", 1e-6, 1e6);
    number(app, "velocity", o.velocity, "driving velocity (slow: quasi-static)", 1e-9, 1e3);
    number(app, "steps", o.steps, "time steps over the perimeter", 100, 100000000);
    app.add_option("--csv", o.csv, "output CSV of T against the rotation angle");
    if (const auto status = gouge_cli::parse(app, argc, argv)) return *status;
    try {
        bool ok = false;
        for (int k : {ROLLING_SIDES}) ok |= k == o.sides;
        if (o.shape == "polygon" && !ok)
            throw gouge_cli::UsageError(fmt::format("--sides: {} is not supported (3-20, 24, 30, 40 or 60)", o.sides));
        if (o.shape == "disk" && app.count("--sides") > 0) throw gouge_cli::UsageError("--sides needs --shape polygon");
        if (o.shape == "polygon" && app.count("--mu-r") > 0) throw gouge_cli::UsageError("--mu-r is for --shape disk");
    } catch (const gouge_cli::UsageError& e) {
        fmt::print(stderr, "gouge-rolling-work: error: {}\n", e.what());
        return 2;
    }
    try {
        if (o.shape == "polygon") return dispatch(o, std::integer_sequence<int, ROLLING_SIDES>{});
        const gouge::Disk d{o.radius};
        const double perimeter = 2.0 * std::numbers::pi * o.radius;
        const double analytic = 4.0 * std::numbers::pi * o.mu_r * o.radius * o.load;
        return roll(o, d, 0.0, gouge::RollingFriction(o.mu_s, o.mu_r), perimeter, analytic,
                    fmt::format("\"mu_r\": {}", o.mu_r));
    } catch (const std::exception& e) {
        fmt::print(stderr, "gouge-rolling-work: error: {}\n", e.what());
        return 3;
    }
}
