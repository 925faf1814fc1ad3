// The Siconos fc2d problems: the reader on all eleven files (and on broken
// ones), the writer's round trip, the solvers' accuracy, and an independent
// oracle (enumeration of every status combination) on the small problems.
#include <catch2/catch.hpp>
#include <Eigen/Dense>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "gouge/solver/fc2d_assembly.hpp"
#include "gouge/io/fc2d_problem.hpp"
#include "gouge/scene/shear_cell.hpp"
#include "gouge/solver/fc2d_solvers.hpp"

using namespace gouge;
namespace fs = std::filesystem;

namespace {
const fs::path data_dir = GOUGE_TEST_DATA "/siconos-fc2d";

std::string text_of(const fs::path& p) {
    std::ifstream f(p);
    std::ostringstream s;
    s << f.rdbuf();
    return s.str();
}

std::string error_of(const std::string& text) {
    try {
        parse_fc2d(text, "broken.dat");
    } catch (const Error& e) {
        return e.what();
    }
    return "";
}
}  // namespace

TEST_CASE("fc2d reader: all eleven Siconos problems, with their sizes and storages", "[fc2d][io]") {
    const std::vector<std::tuple<const char*, int, int>> files{
        {"FC2D_SliderCrankLagrangian00000.dat", 2, 0}, {"FC2D_SliderCrankLagrangian00001.dat", 2, 0},
        {"FrictionContactProblem00031.dat", 11, 1},    {"FrictionContactProblem00394.dat", 6, 0},
        {"FrictionContactProblem00071.dat", 89, 1},    {"FrictionContactProblem00374.dat", 28, 0},
        {"FrictionContactProblem00237.dat", 376, 1},   {"fc2d_granularflowonwall_00667_00000.dat", 667, 2},
        {"fc2d_granularflowonwall_02020_00213.dat", 2020, 2}, {"FrictionContactProblem00727.dat", 367, 1},
        {"fc2d_granularflowonwall_07002_00801.dat", 7002, 2}};
    for (const auto& [name, nc, storage] : files) {
        INFO(name);
        const auto p = read_fc2d(data_dir / name);
        CHECK(p.contacts == nc);
        CHECK(p.storage == storage);
        CHECK(p.W.rows() == 2 * nc);
        CHECK(p.q.size() == 2 * nc);
        CHECK(p.mu.size() == nc);
        for (int i = 0; i < nc; ++i) REQUIRE(p.W.coeff(2 * i, 2 * i) > 0.0);
    }
    // the first entries of the 00031 problem as the file prints them
    const auto p = read_fc2d(data_dir / "FrictionContactProblem00031.dat");
    CHECK(p.W.coeff(0, 0) == Approx(4.435920e-01));
    CHECK(p.W.coeff(1, 1) == Approx(1.330776e+00));
    CHECK(p.mu[0] == Approx(0.9));
}

TEST_CASE("fc2d reader: a dense W is stored column-major, as Siconos stores it", "[fc2d][io]") {
    // a non-symmetric W: a reader that takes the printed lines for rows reads its transpose
    const auto p = parse_fc2d("2\n1\n0\n2\n2\n2\t2\n 1 3\n 2 4\n 0.5 -1\n 0.3\n", "column-major.dat");
    CHECK(p.W.coeff(0, 0) == 1.0);
    CHECK(p.W.coeff(1, 0) == 3.0);
    CHECK(p.W.coeff(0, 1) == 2.0);
    CHECK(p.W.coeff(1, 1) == 4.0);
    // the slider-crank W is not symmetric: its first printed line is its first column
    const auto s = read_fc2d(data_dir / "FC2D_SliderCrankLagrangian00000.dat");
    CHECK(s.W.coeff(1, 0) == Approx(-4.642665883420582986e+02).epsilon(1e-15));
    CHECK(s.W.coeff(0, 1) == Approx(-4.642662921766745967e+02).epsilon(1e-15));
    CHECK(s.W.coeff(2, 1) == Approx(4.616596337492514976e+02).epsilon(1e-15));
    CHECK(s.W.coeff(1, 2) == Approx(4.616593375838677957e+02).epsilon(1e-15));
    // and the sparse-block writer keeps it as it is (column-major blocks)
    const auto back = parse_fc2d(format_fc2d(s), "round trip");
    CHECK((Eigen::MatrixXd(back.W) - Eigen::MatrixXd(s.W)).norm() == 0.0);
}

TEST_CASE("fc2d reader: sparse-block and CSparse matrices are read in Siconos's orders (a non-symmetric W)", "[fc2d][io]") {
    // W = [1 2 5 6; 3 4 7 8; 0 0 9 10; 0 0 11 12]: blocks (0,0), (0,1), (1,1), none at (1,0).
    // Sparse-block: Siconos's SBM stores block entry (i, j) at i + j nbRows and
    // SBM_write_in_file prints it in that order (numerics/src/linalg/SparseBlockMatrix.c),
    // so each block's values come column by column.
    const std::string sbm = "2\n2\n1\n4\n4\n3\n2\n2\n2\t4\t\n2\t4\t\n3\n3\n0\t2\t3\t\n0\t1\t1\t\n"
                            "0\n1\n3\n2\n4\n1\n5\n7\n6\n8\n2\n9\n11\n10\n12\n0.1 0.2 0.3 0.4\n0.5 0.6\n";
    // CSparse (cs_print): under "col j" each line is "row : value"
    const std::string csc = "2\n2\n2\n4\n4\n2\nCSparse Version 3.1.9\n4-by-4, nzmax: 12 nnz: 12, 1-norm: 36\n"
                            "    col 0 : locations 0 to 1\n      0 : 1\n      1 : 3\n"
                            "    col 1 : locations 2 to 3\n      0 : 2\n      1 : 4\n"
                            "    col 2 : locations 4 to 7\n      0 : 5\n      1 : 7\n      2 : 9\n      3 : 11\n"
                            "    col 3 : locations 8 to 11\n      0 : 6\n      1 : 8\n      2 : 10\n      3 : 12\n"
                            "0.1 0.2 0.3 0.4\n0.5 0.6\n";
    Eigen::MatrixXd expected(4, 4);
    expected << 1, 2, 5, 6, 3, 4, 7, 8, 0, 0, 9, 10, 0, 0, 11, 12;
    for (const auto& [text, name] : {std::pair{sbm, "sparse-block.dat"}, std::pair{csc, "csparse.dat"}}) {
        const auto p = parse_fc2d(text, name);
        INFO(name);
        CHECK((Eigen::MatrixXd(p.W) - expected).norm() == 0.0);
        CHECK(p.q[3] == 0.4);
        CHECK(p.mu[1] == 0.6);
        // and the writer's sparse-block text reads back to the same, not the transposed, W
        CHECK((Eigen::MatrixXd(parse_fc2d(format_fc2d(p), "round trip").W) - expected).norm() == 0.0);
    }
}

TEST_CASE("fc2d reader: broken files get an error naming the file, the line and what was expected", "[fc2d][io]") {
    const std::string good = text_of(data_dir / "FrictionContactProblem00394.dat");
    CHECK(error_of("") .find("broken.dat: line 1: the file ends where the dimension (2) was expected") == 0);
    CHECK(error_of("3 2 0") .find("the dimension (2) is 3") != std::string::npos);
    CHECK(error_of("2 2 7 4 4").find("storage type") != std::string::npos);
    CHECK(error_of("2 2 0 5 5").find("number of rows of W is 5, expected 4..4") != std::string::npos);
    CHECK(error_of(good.substr(0, good.size() / 2)).find("the file ends where an entry of the dense W was expected") !=
          std::string::npos);
    std::string bad = good;
    bad.replace(bad.find("e+0"), 3, "x+0");
    CHECK(error_of(bad).find("is not a number") != std::string::npos);
    CHECK(error_of(good + " 1 2 3").find("unexpected text") != std::string::npos);
    const std::string csc = text_of(data_dir / "fc2d_granularflowonwall_00667_00000.dat");
    std::string wrong = csc;
    wrong.replace(wrong.find("col 7 :"), 7, "col 9 :");
    CHECK(error_of(wrong).find("the column number is 9, expected 7..7") != std::string::npos);
    const std::string sbm = text_of(data_dir / "FrictionContactProblem00031.dat");
    CHECK(error_of(sbm.substr(0, sbm.size() - 400)).find("the file ends") != std::string::npos);
    CHECK_THROWS_WITH(read_fc2d("/nonexistent/problem.dat"), Catch::Contains("cannot open /nonexistent/problem.dat"));
}

TEST_CASE("fc2d writer: the sparse-block text reads back to the same problem", "[fc2d][io]") {
    for (const char* name : {"FrictionContactProblem00237.dat", "fc2d_granularflowonwall_00667_00000.dat",
                             "FC2D_SliderCrankLagrangian00000.dat"}) {
        const auto p = read_fc2d(data_dir / name);
        const auto back = parse_fc2d(format_fc2d(p), "round trip");
        CHECK(back.storage == 1);
        CHECK((Eigen::MatrixXd(back.W) - Eigen::MatrixXd(p.W)).norm() == 0.0);
        CHECK((back.q - p.q).norm() == 0.0);
        CHECK((back.mu - p.mu).norm() == 0.0);
    }
}

TEST_CASE("fc2d solvers: the natural-map error below 1e-8 on the well-posed problems", "[fc2d][solver]") {
    for (const char* name : {"FC2D_SliderCrankLagrangian00000.dat", "FC2D_SliderCrankLagrangian00001.dat",
                             "FrictionContactProblem00031.dat", "FrictionContactProblem00394.dat",
                             "FrictionContactProblem00071.dat", "FrictionContactProblem00374.dat",
                             "FrictionContactProblem00237.dat", "fc2d_granularflowonwall_00667_00000.dat",
                             "FrictionContactProblem00727.dat"}) {
        INFO(name);
        const auto p = read_fc2d(data_dir / name);
        Eigen::VectorXd r;
        const auto newton = solve_fc2d<Fc2dActiveSetNewton>(p, r);
        CHECK(newton.converged);
        CHECK(newton.relative_error <= 1e-10);
        // the returned r in the problem's own scale: the error recomputed from scratch
        Eigen::VectorXd u;
        CHECK(fc2d::natural_map_norm(p, p.q, r, u) / p.q.norm() == Approx(newton.relative_error).margin(1e-12));
        Eigen::VectorXd r2;
        const auto nlgs = solve_fc2d<Fc2dNlgs>(p, r2);
        CHECK(nlgs.converged);
        CHECK(nlgs.relative_error <= 1e-8);
    }
}

TEST_CASE("fc2d solvers: a problem of scale 1e-18 is solved to the same relative accuracy", "[fc2d][solver]") {
    const auto p = read_fc2d(data_dir / "fc2d_granularflowonwall_00667_00000.dat");
    REQUIRE(p.q.norm() < 1e-16);  // below DBL_EPSILON: Siconos's error is then not divided by |q|
    Eigen::VectorXd r;
    const auto rep = solve_fc2d<Fc2dActiveSetNewton>(p, r);
    CHECK(rep.relative_error <= 1e-10);
    CHECK(rep.error == Approx(rep.relative_error * p.q.norm()).epsilon(1e-12));
    CHECK(r.norm() > 0.0);
}

TEST_CASE("fc2d solvers: a capped run says it did not converge and returns its best iterate", "[fc2d][solver]") {
    const auto p = read_fc2d(data_dir / "fc2d_granularflowonwall_02020_00213.dat");
    Fc2dSettings s;
    s.max_iterations = 200;
    Eigen::VectorXd r;
    const auto rep = solve_fc2d<Fc2dNlgs>(p, r, s);
    CHECK_FALSE(rep.converged);
    CHECK(rep.iterations == 200);
    CHECK(rep.message.find("not converged") != std::string::npos);
    CHECK(std::isfinite(rep.relative_error));
    CHECK(r.allFinite());
}

namespace {
// Every status combination (open, stick, slide±) of every contact, the
// status equations solved densely, the admissible solutions kept: an oracle
// independent of both solvers (4^nc combinations; small problems only).
std::vector<Eigen::VectorXd> enumerate_solutions(const Fc2dProblem& p) {
    const int nc = p.contacts, n = 2 * nc;
    const Eigen::MatrixXd W(p.W);
    std::vector<Eigen::VectorXd> found;
    long combos = 1;
    for (int i = 0; i < nc; ++i) combos *= 4;
    for (long c = 0; c < combos; ++c) {
        Eigen::MatrixXd A = Eigen::MatrixXd::Zero(n, n);
        Eigen::VectorXd b = Eigen::VectorXd::Zero(n);
        std::vector<int> st(nc);
        long code = c;
        for (int i = 0; i < nc; ++i, code /= 4) {
            st[i] = static_cast<int>(code % 4);
            const int rn = 2 * i, rt = rn + 1;
            if (st[i] == 0) {
                A(rn, rn) = 1, A(rt, rt) = 1;
            } else {
                A.row(rn) = W.row(rn), b[rn] = -p.q[rn];
                if (st[i] == 1) {
                    A.row(rt) = W.row(rt), b[rt] = -p.q[rt];
                } else {
                    A(rt, rt) = 1, A(rt, rn) = st[i] == 2 ? p.mu[i] : -p.mu[i];  // 2: r_t = −μ r_n (u_t > 0)
                }
            }
        }
        const Eigen::FullPivLU<Eigen::MatrixXd> lu(A);
        if (!lu.isInvertible()) continue;
        const Eigen::VectorXd r = lu.solve(b), u = W * r + p.q;
        const double tol = 1e-9 * (1.0 + p.q.norm());
        bool ok = true;
        for (int i = 0; i < nc && ok; ++i) {
            const double Rn = r[2 * i], Rt = r[2 * i + 1], Un = u[2 * i], Ut = u[2 * i + 1], mu = p.mu[i];
            if (st[i] == 0) ok = Un >= -tol;
            if (st[i] == 1) ok = Rn >= -tol && std::abs(Rt) <= mu * Rn + tol;
            if (st[i] == 2) ok = Rn >= -tol && Ut >= -tol;
            if (st[i] == 3) ok = Rn >= -tol && Ut <= tol;
        }
        if (ok) found.push_back(r);
    }
    return found;
}
}  // namespace

TEST_CASE("fc2d solvers equal an enumeration of all contact statuses on the small problems", "[fc2d][solver]") {
    for (const char* name : {"FC2D_SliderCrankLagrangian00000.dat", "FrictionContactProblem00394.dat"}) {
        INFO(name);
        const auto p = read_fc2d(data_dir / name);
        const auto solutions = enumerate_solutions(p);
        REQUIRE(!solutions.empty());
        Eigen::VectorXd r;
        const auto rep = solve_fc2d<Fc2dActiveSetNewton>(p, r);
        REQUIRE(rep.converged);
        double nearest = INFINITY;
        for (const auto& s : solutions) nearest = std::min(nearest, (s - r).norm() / std::max(1e-300, s.norm()));
        CHECK(nearest < 1e-6);
    }
}

TEST_CASE("fc2d diagnosis: the rounded granular W are indefinite, the slider-crank W is not symmetric", "[fc2d]") {
    const auto wall = diagnose_fc2d(read_fc2d(data_dir / "fc2d_granularflowonwall_02020_00213.dat"));
    CHECK(wall.negative_eigenvalues > 0);
    CHECK(wall.asymmetry == 0.0);
    CHECK(diagnose_fc2d(read_fc2d(data_dir / "fc2d_granularflowonwall_00667_00000.dat")).negative_eigenvalues == 0);
    CHECK(diagnose_fc2d(read_fc2d(data_dir / "FC2D_SliderCrankLagrangian00000.dat")).asymmetry > 1e-8);
}

TEST_CASE("fc2d export: a shear-cell step is an fc2d problem that gouge's impulses solve", "[fc2d][io]") {
    ShearCellSettings s;
    s.particles = 150;
    s.tolerance = 1e-6;
    ShearCell<Disk, Coulomb> cell(s, Coulomb(0.4));
    cell.compact();
    cell.start_shear();
    for (int k = 0; k < 20; ++k) cell.step();
    const auto& pairs = cell.stepper().pair_contacts();
    const auto& motion = cell.system().motion;
    const Fc2dProblem p = fc2d_problem_of(pairs, std::span<const BodyMotion>(motion));
    REQUIRE(p.contacts == static_cast<int>(pairs.size()));
    REQUIRE(p.contacts > 100);
    // the diagonal blocks are the NLGS's Delassus blocks, W is symmetric
    const Eigen::SparseMatrix<double> W = p.W;
    double worst = 0.0;
    for (int a = 0; a < p.contacts; ++a)
        for (int x = 0; x < 2; ++x)
            for (int y = 0; y < 2; ++y)
                worst = std::max(worst, std::abs(W.coeff(2 * a + x, 2 * a + y) - pairs.rows[a].W[2 * x + y]));
    CHECK(worst < 1e-12);
    CHECK((W - Eigen::SparseMatrix<double>(W.transpose())).norm() < 1e-13 * W.norm());
    // u = W R + q is every contact's local velocity at the step's end
    const Eigen::VectorXd R = fc2d_impulses_of(pairs);
    const Eigen::VectorXd u = p.W * R + p.q;
    double du = 0.0, scale = 0.0;
    for (int a = 0; a < p.contacts; ++a) {
        const auto& r = pairs.rows[a];
        const auto U = detail::current_local_velocity(r, motion[r.i], motion[r.j]);
        du = std::max({du, std::abs(u[2 * a] - U[0]), std::abs(u[2 * a + 1] - U[1])});
        scale = std::max({scale, std::abs(U[0]), std::abs(U[1])});
    }
    CHECK(du < 1e-10 * scale);
    // gouge's impulses solve it to about the NLGS tolerance; the fc2d solver from zero to 1e-8
    Eigen::VectorXd ignored;
    const double err = fc2d::natural_map_norm(p, p.q, R, ignored) / p.q.norm();
    INFO("natural-map error of the NLGS impulses " << err);
    CHECK(err < 1e-3);
    Eigen::VectorXd r;
    Fc2dSettings fs;
    fs.tolerance = 1e-8;
    const auto rep = solve_fc2d<Fc2dActiveSetNewton>(p, r, fs);
    INFO("from zero: " << rep.relative_error << " in " << rep.iterations << " iterations");
    CHECK(rep.relative_error <= 1e-8);
    // the text round trip keeps every digit
    const Fc2dProblem back = parse_fc2d(format_fc2d(p), "exported.dat");
    CHECK((Eigen::SparseMatrix<double>(back.W) - W).norm() == 0.0);
    CHECK((back.q - p.q).norm() == 0.0);
    CHECK((back.mu - p.mu).norm() == 0.0);
}
