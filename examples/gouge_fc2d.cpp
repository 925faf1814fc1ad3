// gouge-fc2d: solves one 2D frictional contact problem of Siconos's text
// format (../shared/data/siconos-fc2d) and prints, as one JSON line,
//   {"file", "contacts", "solver", "iterations", "seconds", "error",
//    "relative_error", "converged", "message"}
// with "error" measured as Siconos's fc2d_compute_error does (natural-map
// error over ‖q‖). --out writes r then u, one value a line, in the file's order.
// Exit status: 0 converged, 1 not converged (said on stderr, the best iterate
// is still written), 2 bad options or a malformed file.
#include <fstream>
#include <iostream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "gouge/io/atomic_file.hpp"
#include "common/cli.hpp"
#include "gouge/io/fc2d_problem.hpp"
#include "gouge/solver/fc2d_solvers.hpp"

int main(int argc, char** argv) {
    std::string file, solver = "nlgs-newton", out;
    gouge::Fc2dSettings s;
    long long max_iter = s.max_iterations;
    CLI::App app("Solves a 2D frictional contact problem (Siconos text format) and prints JSON.", "gouge-fc2d");
    gouge_cli::configure(app, false);
    app.add_option("FILE", file, "the problem file (Siconos fc2d text format)")->required();
    app.add_option("--solver", solver, "nlgs (Gauss-Seidel) or nlgs-newton (then active-set Newton)")
        ->check(CLI::IsMember({"nlgs", "nlgs-newton"}));
    gouge_cli::number(app, "tol", s.tolerance, "tolerance on the natural-map error / |q|", 1e-300, 1.0);
    gouge_cli::number(app, "max-iter", max_iter, "iteration cap (sweeps)", 1, 1e9);
    app.add_option("--out", out, "write the solution: r then u, one value a line");
    if (const auto status = gouge_cli::parse(app, argc, argv)) return *status;
    gouge::Fc2dProblem p;
    try {
        s.max_iterations = static_cast<long>(max_iter);
        p = gouge::read_fc2d(file);
    } catch (const std::exception& e) {
        fmt::print(stderr, "gouge-fc2d: error: {}\n", e.what());
        return 2;
    }
    try {
        Eigen::VectorXd r;
        const gouge::Fc2dReport rep = solver == "nlgs" ? gouge::solve_fc2d<gouge::Fc2dNlgs>(p, r, s)
                                                       : gouge::solve_fc2d<gouge::Fc2dActiveSetNewton>(p, r, s);
        if (!out.empty()) {
            const Eigen::VectorXd u = p.W * r + p.q;
            std::string text;
            for (int k = 0; k < r.size(); ++k) text += fmt::format("{:.17g}\n", r[k]);
            for (int k = 0; k < u.size(); ++k) text += fmt::format("{:.17g}\n", u[k]);
            gouge::write_file_atomically(out, text);
        }
        const gouge::Fc2dDiagnosis diag = gouge::diagnose_fc2d(p);
        std::string why;
        if (!rep.converged && diag.negative_eigenvalues > 0)
            why = fmt::format("; W is not positive semi-definite ({} negative eigenvalues of its symmetric part), so the "
                              "problem is not monotone and may have no solution this close",
                              diag.negative_eigenvalues);
        else if (!rep.converged && diag.asymmetry > 1e-12)
            why = fmt::format("; W is not symmetric (asymmetry {:.2g})", diag.asymmetry);
        nlohmann::json j{{"file", file},          {"contacts", p.contacts},
                         {"solver", rep.solver},  {"iterations", rep.iterations},
                         {"seconds", rep.seconds}, {"error", rep.error},
                         {"relative_error", rep.relative_error}, {"converged", rep.converged},
                         {"q_norm", p.q.norm()},  {"message", rep.message + why},
                         {"W_asymmetry", diag.asymmetry}, {"W_negative_eigenvalues", diag.negative_eigenvalues}};
        fmt::print("{}\n", j.dump());
        if (!rep.converged) {
            fmt::print(stderr, "gouge-fc2d: {}: {}{}\n", file, rep.message, why);
            return 1;
        }
        return 0;
    } catch (const std::exception& e) {
        fmt::print(stderr, "gouge-fc2d: error: {}: {}\n", file, e.what());
        return 3;
    }
}
