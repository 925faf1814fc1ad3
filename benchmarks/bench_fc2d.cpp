// fc2d benchmark: every Siconos problem of a directory solved by gouge's two
// solvers (NLGS, NLGS + active-set Newton) and, when built with Siconos
// (libsiconos-numerics-dev), by Siconos's fc2d_nsgs; errors are all measured
// by gouge's fc2d natural-map error (the measure of fc2d_compute_error). The
// "at equal error" columns time gouge's NLGS + Newton solver to the error
// that Siconos reached, so the ratio compares equal accuracy.
// Usage: gouge-bench-fc2d DIR [--max-iter K] [--tol T] [--repeat R] [--commit C] [--machine M]
// Prints one CSV row per problem and solver.
#include <algorithm>
#include <chrono>
#include <filesystem>
#include <iostream>

#include <fmt/format.h>

#include "common/cli.hpp"
#include "gouge/io/fc2d_problem.hpp"
#include "gouge/solver/fc2d_solvers.hpp"

#ifdef GOUGE_HAVE_SICONOS
#include <FrictionContactProblem.h>
#include <Friction_cst.h>
#include <NonSmoothDrivers.h>
#include <SolverOptions.h>
#include <fc2d_Solvers.h>
#endif

namespace fs = std::filesystem;

namespace {

struct Row {
    std::string solver;
    long iterations = 0;
    double seconds = 0.0, error = NAN;
    bool converged = false;
};

template <class Solver>
Row time_gouge(const gouge::Fc2dProblem& p, const gouge::Fc2dSettings& s, int repeat) {
    Row best;
    best.seconds = INFINITY;
    for (int k = 0; k < repeat; ++k) {
        Eigen::VectorXd r;
        const auto rep = gouge::solve_fc2d<Solver>(p, r, s);
        if (rep.seconds < best.seconds) best = {rep.solver, rep.iterations, rep.seconds, rep.relative_error, rep.converged};
    }
    return best;
}

#ifdef GOUGE_HAVE_SICONOS
Row time_siconos(const fs::path& file, const gouge::Fc2dProblem& p, double tol, long max_iter, int repeat) {
    Row best;
    best.solver = "siconos-fc2d_nsgs";
    best.seconds = INFINITY;
    // Siconos's fc2d_driver takes dense and sparse-block matrices only: a
    // compressed-column problem is handed over in gouge's sparse-block text
    fs::path source = file;
    if (p.storage == 2) {
        source = fs::temp_directory_path() / ("gouge-bench-" + file.filename().string());
        gouge::write_fc2d(p, source);
    }
    for (int k = 0; k < repeat; ++k) {
        FrictionContactProblem* problem = frictionContact_new_from_filename(source.c_str());
        SolverOptions* options = solver_options_create(SICONOS_FRICTION_2D_NSGS);
        options->iparam[SICONOS_IPARAM_MAX_ITER] = static_cast<int>(max_iter);
        options->dparam[SICONOS_DPARAM_TOL] = tol;
        std::vector<double> r(2 * p.contacts, 0.0), u(2 * p.contacts, 0.0);
        const auto t0 = std::chrono::steady_clock::now();
        const int info = fc2d_driver(problem, r.data(), u.data(), options);
        const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        Eigen::VectorXd rv = Eigen::Map<Eigen::VectorXd>(r.data(), static_cast<long>(r.size())), uv;
        const double err = gouge::fc2d::natural_map_norm(p, p.q, rv, uv) / std::max(p.q.norm(), 1e-300);
        if (seconds < best.seconds)
            best = {best.solver, options->iparam[SICONOS_IPARAM_ITER_DONE], seconds, err, info == 0 && err <= tol};
        solver_options_delete(options);
        frictionContactProblem_free(problem);
    }
    if (source != file) fs::remove(source);
    return best;
}
#endif

}  // namespace

int main(int argc, char** argv) {
    std::string dir, commit = "unknown", machine = "unknown";
    long long max_iter = 100000;
    double tol = 1e-8;
    int repeat = 3;
    CLI::App app("Times the fc2d solvers (and Siconos's NSGS when built with it). Compressed-column problems reach "
                 "Siconos as sparse-block text (its fc2d_driver takes no CSC).",
                 "gouge-bench-fc2d");
    gouge_cli::configure(app, false);
    app.add_option("DIR", dir, "directory of problem files (.dat)")->required()->check(CLI::ExistingDirectory);
    gouge_cli::number(app, "max-iter", max_iter, "iteration cap of every solver", 1, 1e9);
    gouge_cli::number(app, "tol", tol, "tolerance on the natural-map error / |q|", 1e-300, 1.0);
    gouge_cli::number(app, "repeat", repeat, "runs per case (the fastest is kept)", 1, 1000);
    app.add_option("--commit", commit, "commit measured");
    app.add_option("--machine", machine, "machine measured on");
    if (const auto status = gouge_cli::parse(app, argc, argv)) return *status;
    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(dir))
        if (e.path().extension() == ".dat") files.push_back(e.path());
    std::sort(files.begin(), files.end(), [](const fs::path& a, const fs::path& b) { return fs::file_size(a) < fs::file_size(b); });
    fmt::print("commit,machine,problem,contacts,solver,iterations,seconds,error,converged,siconos_error,seconds_at_siconos_error\n");
    for (const auto& f : files) {
        const auto p = gouge::read_fc2d(f);
        gouge::Fc2dSettings s;
        s.tolerance = tol;
        s.max_iterations = static_cast<long>(max_iter);
        const std::string name = f.stem().string();
        auto print = [&](const Row& r, double siconos_error, double seconds_at) {
            fmt::print("{},{},{},{},{},{},{:.6g},{:.3g},{},{:.3g},{:.6g}\n", commit, machine, name, p.contacts, r.solver,
                       r.iterations, r.seconds, r.error, r.converged ? 1 : 0, siconos_error, seconds_at);
            std::fflush(stdout);
        };
        print(time_gouge<gouge::Fc2dNlgs>(p, s, repeat), NAN, NAN);
        print(time_gouge<gouge::Fc2dActiveSetNewton>(p, s, repeat), NAN, NAN);
#ifdef GOUGE_HAVE_SICONOS
        const Row sic = time_siconos(f, p, tol, max_iter, repeat);
        gouge::Fc2dSettings at = s;
        at.tolerance = std::max(sic.error, 1e-300);
        const Row equal = time_gouge<gouge::Fc2dActiveSetNewton>(p, at, repeat);
        print(sic, sic.error, equal.error <= sic.error ? equal.seconds : NAN);
#endif
    }
    return 0;
}
