// gouge against Box2D 2.4 on the same scene, side by side in one run: N
// polydisperse disks (or octagons) placed at random in a box of width L and
// settling under gravity on a floor, friction 0.4, no restitution, both with
// the same number of solver iterations per step (gouge: NLGS capped at K
// sweeps with no tolerance exit; Box2D: K velocity iterations and 3 position
// iterations). Both start from the same positions; S_warm steps settle the
// packing untimed, then S steps are timed. Contact updates: contact points ×
// iterations (Box2D: the points of the touching contacts' manifolds).
// Differences of scene: Box2D's box has side walls, gouge's is periodic in x
// (gouge has no vertical walls); Box2D disks/polygons carry its linear slop
// (0.005 m) and Baumgarte-style position correction, gouge none.
// Usage: gouge-bench-box2d [--particles N] [--shape disk|octagon] [--iterations K] [--steps S] [--warmup S]
//                          [--threads T] [--commit C] [--machine M] [--header]
#include <box2d/box2d.h>

#include <chrono>
#include <iostream>
#include <random>

#include <fmt/format.h>

#include "bench_cli.hpp"
#include "gouge/gouge.hpp"

namespace {

struct Scene {
    std::vector<double> d;
    std::vector<gouge::Vec2> x;
    std::vector<double> angle;
    double L = 0.0, H = 0.0;
};

Scene make_scene(std::size_t n, std::uint64_t seed) {
    Scene s;
    std::mt19937_64 rng(seed);
    const gouge::UniformByVolumeFraction sizes(0.6, 2.4);
    s.d.resize(n);
    for (double& v : s.d) v = sizes(rng);
    double area = 0.0;
    for (double v : s.d) area += 0.25 * M_PI * v * v;
    s.L = std::sqrt(area / 0.8) * 1.5;  // a box wider than tall
    s.x = gouge::random_placement(s.d, s.L, 0.5, rng, s.H);
    std::uniform_real_distribution<double> a(0.0, 2.0 * M_PI);
    for (std::size_t k = 0; k < n; ++k) s.angle.push_back(a(rng));
    return s;
}

struct Result {
    double seconds = 0.0, contacts = 0.0, updates = 0.0;
};

template <class S>
Result run_gouge(const Scene& sc, int iterations, int warm, int steps, double dt, int threads) {
    gouge::System<S> sys;
    sys.box = gouge::PeriodicBox{sc.L};
    sys.gravity = {0.0, -10.0};
    for (std::size_t k = 0; k < sc.d.size(); ++k)
        sys.add_particle(S::from_diameter(sc.d[k]), gouge::Pose{sc.x[k], sc.angle[k]}, 1.0);
    sys.add_wall(gouge::HorizontalWall{0.0, 1.0, 0.0});
    gouge::StepSettings st;
    st.dt = dt;
    st.alert = 0.02;
    st.overlap_correction = 0.0;  // as in the recorded results (benchmarks/results/box2d.csv)
    st.compute_error = false;
    st.nlgs.tolerance = 1e-300;  // never exits early: exactly `iterations` sweeps
    st.nlgs.max_iterations = iterations;
    st.threads = threads;
    gouge::MoreauJean<S, gouge::Coulomb, gouge::Coulomb> stepper(gouge::Coulomb(0.4), gouge::Coulomb(0.4), st);
    for (int k = 0; k < warm; ++k) stepper.step(sys);
    Result r;
    const auto t0 = std::chrono::steady_clock::now();
    for (int k = 0; k < steps; ++k) {
        const auto rep = stepper.step(sys);
        r.contacts += static_cast<double>(rep.pair_contacts + rep.wall_contacts);
        r.updates += static_cast<double>(rep.solve.updates);
    }
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return r;
}

Result run_box2d(const Scene& sc, bool octagon, int iterations, int warm, int steps, double dt) {
    b2World world(b2Vec2(0.0f, -10.0f));
    b2BodyDef ground_def;
    b2Body* ground = world.CreateBody(&ground_def);
    const float L = static_cast<float>(sc.L), top = static_cast<float>(4.0 * sc.H + 10.0);
    for (auto [a, b] : {std::pair{b2Vec2(0, 0), b2Vec2(L, 0)}, std::pair{b2Vec2(0, 0), b2Vec2(0, top)},
                        std::pair{b2Vec2(L, 0), b2Vec2(L, top)}}) {
        b2EdgeShape edge;
        edge.SetTwoSided(a, b);
        b2FixtureDef f;
        f.shape = &edge;
        f.friction = 0.4f;
        ground->CreateFixture(&f);
    }
    for (std::size_t k = 0; k < sc.d.size(); ++k) {
        b2BodyDef def;
        def.type = b2_dynamicBody;
        def.position.Set(static_cast<float>(sc.x[k].x()), static_cast<float>(sc.x[k].y()));
        def.angle = static_cast<float>(sc.angle[k]);
        b2Body* body = world.CreateBody(&def);
        b2FixtureDef f;
        f.density = 1.0f;
        f.friction = 0.4f;
        f.restitution = 0.0f;
        b2CircleShape circle;
        b2PolygonShape polygon;
        const float R = static_cast<float>(0.5 * sc.d[k]);
        if (octagon) {
            b2Vec2 v[8];
            for (int i = 0; i < 8; ++i) v[i].Set(R * std::cos(i * M_PI / 4), R * std::sin(i * M_PI / 4));
            polygon.Set(v, 8);
            f.shape = &polygon;
        } else {
            circle.m_radius = R;
            f.shape = &circle;
        }
        body->CreateFixture(&f);
    }
    const float h = static_cast<float>(dt);
    for (int k = 0; k < warm; ++k) world.Step(h, iterations, 3);
    Result r;
    const auto t0 = std::chrono::steady_clock::now();
    for (int k = 0; k < steps; ++k) {
        world.Step(h, iterations, 3);
        double points = 0.0;
        for (b2Contact* c = world.GetContactList(); c; c = c->GetNext())
            if (c->IsTouching()) points += c->GetManifold()->pointCount;
        r.contacts += points;
        r.updates += points * iterations;
    }
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return r;
}

}  // namespace

int main(int argc, char** argv) {
    long long particles = 2000;
    int iterations = 50, steps = 200, warm = 300, threads = 1;
    std::string shape = "disk";
    gouge::bench::Provenance where;
    CLI::App app("gouge and Box2D on the same settling box, side by side.", "gouge-bench-box2d");
    gouge_cli::configure(app, false);
    using gouge_cli::number;
    number(app, "particles", particles, "particles", 10, 1000000);
    app.add_option("--shape", shape, "disk or octagon")->check(CLI::IsMember({"disk", "octagon"}));
    number(app, "iterations", iterations, "solver iterations per step (both engines)", 1, 100000);
    number(app, "steps", steps, "timed steps", 1, 1000000);
    number(app, "warmup", warm, "untimed settling steps before", 0, 1000000);
    number(app, "threads", threads, "gouge's NLGS threads (Box2D 2.4 steps on one)", 1, 64);
    gouge::bench::add_provenance(app, where);
    if (const auto status = gouge_cli::parse(app, argc, argv)) return *status;
    const std::string& commit = where.commit;
    const std::string& machine = where.machine;
    if (where.header)
        fmt::print("commit,machine,engine,shape,particles,iterations,steps,seconds,steps_per_second,"
                   "contact_points_per_step,contact_updates_per_second\n");
    const Scene sc = make_scene(static_cast<std::size_t>(particles), 7);
    const double dt = 1.0 / 60.0;
    auto print = [&](const char* engine, const Result& r) {
        fmt::print("{},{},{},{},{},{},{},{:.4f},{:.2f},{:.1f},{:.4g}\n", commit, machine, engine, shape, particles,
                   iterations, steps, r.seconds, steps / r.seconds, r.contacts / steps, r.updates / r.seconds);
        std::fflush(stdout);
    };
    const bool oct = shape == "octagon";
    print("box2d-2.4", run_box2d(sc, oct, iterations, warm, steps, dt));
    const std::string engine = threads == 1 ? "gouge" : fmt::format("gouge-{}-threads", threads);
    if (oct)
        print(engine.c_str(), run_gouge<gouge::RegularPolygon<8>>(sc, iterations, warm, steps, dt, threads));
    else
        print(engine.c_str(), run_gouge<gouge::Disk>(sc, iterations, warm, steps, dt, threads));
    return 0;
}
