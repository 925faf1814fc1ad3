// gouge-reproduce: the study's two sets of shear-cell runs in one command
// (Estrada, Azéma, Radjai & Taboada, PRE 84, 011306, 2011): disks with rolling
// friction μ_r and regular polygons with n_s sides, several seeds each, each
// case one gouge-shear run in DIR/cases/NAME. Then the results are collected
// into DIR/results.csv (one row per run) and DIR/points.csv (one row per point
// of the figures: mean over seeds, pooled standard deviation, and the
// standard error across seeds, or one seed's block-average standard error).
//
//   run here:        gouge-reproduce --out DIR [--jobs J] ...
//   run elsewhere:   gouge-reproduce --out DIR --list ... > cases.txt
//                    (one gouge-shear command a line: GNU parallel, a Slurm array)
//                    gouge-reproduce --out DIR --collect ...
//
// A case whose summary.json says "completed" is never run again; an
// interrupted one continues from its checkpoint (gouge-shear --resume); a
// failed one is moved aside (NAME.attempt-K) and run again, so nothing
// computed is lost. Interrupting gouge-reproduce (SIGINT/SIGTERM) interrupts
// its runs, which write their checkpoints.
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "gouge/core/error.hpp"
#include "gouge/io/atomic_file.hpp"
#include "common/cli.hpp"
#include "gouge/io/csv_writer.hpp"
#include "gouge/solver/step_settings.hpp"
#include "gouge/version.hpp"

namespace fs = std::filesystem;

namespace {

std::atomic<bool> stop_requested{false};
extern "C" void on_signal(int) { stop_requested = true; }

struct Options {
    std::string mu_r = "0,0.01,0.02,0.05,0.1,0.15,0.2,0.3";
    std::string sides = "3,4,5,6,8,10,12,20";
    long long seeds = 2;
    long long particles = 7500;
    double strain = 5.0;
    double mu_s = 0.4;
    int jobs = 0;
    int threads = 1;
    std::string out = "reproduce-out";
    std::string shear_exe;
    std::string shear_args;
    double overlap_correction = gouge::default_overlap_correction;
    std::string cell = "walls";
    bool list = false, collect_only = false, quiet = false, resume = false;
};

/// One run of gouge-shear.
struct Case {
    std::string name, set;  // set: "disks" or "polygons"
    double mu_r = 0.0;
    int sides = 0;
    long long seed = 1;
    /// The abscissa of Fig. 2b: μ_r, or (1/4) tan(π/(2 n_s)).
    [[nodiscard]] double equivalent_mu_r() const {
        return set == "disks" ? mu_r : 0.25 * std::tan(M_PI / (2.0 * sides));
    }
};

std::vector<double> parse_list(const std::string& option, const std::string& text) {
    std::vector<double> v;
    for (const std::string& item : gouge_cli::comma_items(text)) {
        if (item.empty()) continue;
        std::size_t used = 0;
        double x = 0.0;
        try {
            x = std::stod(item, &used);
        } catch (const std::exception&) {
            used = 0;
        }
        if (used != item.size() || !std::isfinite(x))
            throw gouge_cli::UsageError(fmt::format("--{}: '{}' is not a number", option, item));
        v.push_back(x);
    }
    return v;
}

std::vector<std::string> split_words(const std::string& s) {
    std::vector<std::string> w;
    std::stringstream ss(s);
    std::string x;
    while (ss >> x) w.push_back(x);
    return w;
}

std::vector<Case> make_cases(const Options& o) {
    std::vector<Case> cases;
    // runs of the two cells never share a name (and so are never taken for each other)
    const std::string cell_suffix = o.cell == "walls" ? "" : "_lees-edwards";
    for (long long seed = 1; seed <= o.seeds; ++seed) {
        for (double m : parse_list("mu-r", o.mu_r)) {
            if (m < 0.0 || m > 10.0) throw gouge_cli::UsageError(fmt::format("--mu-r: {} is outside [0, 10]", m));
            cases.push_back({fmt::format("disks_mur{:.4g}_seed{}{}", m, seed, cell_suffix), "disks", m, 0, seed});
        }
        for (double n : parse_list("sides", o.sides)) {
            const int k = static_cast<int>(n);
            if (k != n || (!(k >= 3 && k <= 8) && k != 10 && k != 12 && k != 15 && k != 20 && k != 30 && k != 60))
                throw gouge_cli::UsageError(fmt::format("--sides: {} is not supported (3-8, 10, 12, 15, 20, 30 or 60)", n));
            cases.push_back({fmt::format("polygons_ns{:02d}_seed{}{}", k, seed, cell_suffix), "polygons", 0.0, k, seed});
        }
    }
    return cases;
}

std::vector<std::string> command_of(const Options& o, const Case& c) {
    std::vector<std::string> a{o.shear_exe,
                               "--particles", std::to_string(o.particles),
                               "--strain", fmt::format("{}", o.strain),
                               "--mu-s", fmt::format("{}", o.mu_s),
                               "--seed", std::to_string(c.seed),
                               "--out", (fs::path(o.out) / "cases" / c.name).string(),
                               "--quiet"};
    if (c.set == "disks") {
        a.insert(a.end(), {"--mu-r", fmt::format("{}", c.mu_r)});
    } else {
        a.insert(a.end(), {"--shape", "polygon", "--sides", std::to_string(c.sides)});
    }
    a.insert(a.end(), {"--overlap-correction", fmt::format("{}", o.overlap_correction)});
    if (o.cell != "walls") a.insert(a.end(), {"--cell", o.cell});
    if (o.threads > 1) a.insert(a.end(), {"--threads", std::to_string(o.threads)});
    for (auto& w : split_words(o.shear_args)) a.push_back(w);
    return a;
}

std::string shell_quote(const std::string& s) {
    if (s.find_first_of(" \t'\"$\\`!*?") == std::string::npos) return s;
    std::string q = "'";
    for (char ch : s) q += ch == '\'' ? std::string("'\\''") : std::string(1, ch);
    return q + "'";
}

nlohmann::json read_summary(const fs::path& dir) {
    std::ifstream in(dir / "summary.json");
    if (!in) return nullptr;
    try {
        return nlohmann::json::parse(in);
    } catch (const nlohmann::json::exception&) {
        return nullptr;  // cannot be: summaries are written atomically; treated as not done
    }
}

bool completed(const fs::path& dir) {
    const auto j = read_summary(dir);
    return j.is_object() && j.value("status", "") == "completed";
}

std::string duration(double s) {
    if (s < 120) return fmt::format("{:.0f}s", s);
    if (s < 7200) return fmt::format("{:.0f}m{:02.0f}s", std::floor(s / 60), std::fmod(s, 60));
    return fmt::format("{:.0f}h{:02.0f}m", std::floor(s / 3600), std::fmod(s / 60, 60));
}

/// Starts gouge-shear for a case, its output into DIR/cases/NAME/log.txt.
pid_t start(const Options& o, const Case& c) {
    const fs::path dir = fs::path(o.out) / "cases" / c.name;
    const auto before = read_summary(dir);
    const bool resumable = fs::exists(dir / "checkpoint.bin") && before.is_object() &&
                           before.value("status", "") == "interrupted";
    if (fs::exists(dir) && !resumable) {  // a failed attempt, or one without checkpoint: keep it aside
        int k = 1;
        while (fs::exists(dir.string() + fmt::format(".attempt-{}", k))) ++k;
        fs::rename(dir, dir.string() + fmt::format(".attempt-{}", k));
    }
    fs::create_directories(dir);
    auto args = command_of(o, c);
    if (resumable) args.push_back("--resume");  // an interrupted run continues from its checkpoint
    const std::string log = (dir / "log.txt").string();
    const pid_t pid = fork();
    gouge::require(pid >= 0, "gouge-reproduce: fork failed");
    if (pid == 0) {
        std::FILE* f = std::freopen(log.c_str(), resumable ? "a" : "w", stdout);
        if (f == nullptr) _exit(126);
        dup2(fileno(stdout), fileno(stderr));
        std::vector<char*> argv;
        for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
        argv.push_back(nullptr);
        execv(argv[0], argv.data());
        std::fprintf(stderr, "gouge-reproduce: cannot run %s\n", argv[0]);
        _exit(127);
    }
    return pid;
}

/// Pooled statistics of one quantity over the seeds of a point: the mean of
/// the seeds' means, and its standard error from the spread of the seeds'
/// means (independent runs); with one seed, that run's own block-averaged
/// standard error.
struct Pooled {
    double sum = 0.0, sum_sq = 0.0, sum_var = 0.0, run_sem = NAN;
    int n = 0;
    void add(double mean, double std, double sem) {
        if (!std::isfinite(mean)) return;
        sum += mean;
        sum_sq += mean * mean;
        sum_var += std::isfinite(std) ? std * std : 0.0;
        run_sem = sem;
        ++n;
    }
    [[nodiscard]] double mean() const { return n ? sum / n : NAN; }
    /// std of all samples together: within-run variance plus between-run spread
    [[nodiscard]] double std() const {
        if (!n) return NAN;
        const double m = mean();
        return std::sqrt(std::max(0.0, sum_var / n + sum_sq / n - m * m));
    }
    /// Standard error of mean(): across seeds (n ≥ 2), else the single run's.
    [[nodiscard]] double sem() const {
        if (n < 2) return n ? run_sem : NAN;
        const double m = mean();
        const double var = std::max(0.0, (sum_sq - n * m * m) / (n - 1));
        return std::sqrt(var / n);
    }
};

// The quantities collected: a name, and the JSON path of a {"mean", "std"} object or a number.
const std::vector<std::pair<std::string, std::vector<std::string>>> quantities = {
    {"q_over_p", {"q_over_p"}},
    {"solid_fraction", {"solid_fraction"}},
    {"coordination", {"coordination"}},
    {"coordination_backbone", {"coordination_backbone"}},
    {"floating_fraction", {"floating_fraction"}},
    {"a_c", {"anisotropy", "a_c"}},
    {"a_n", {"anisotropy", "a_n"}},
    {"a_t", {"anisotropy", "a_t"}},
    {"harmonic_q_over_p", {"anisotropy", "harmonic_q_over_p"}},
    {"a_c_fit", {"anisotropy", "from_histograms", "a_c"}},
    {"a_n_fit", {"anisotropy", "from_histograms", "a_n"}},
    {"a_t_fit", {"anisotropy", "from_histograms", "a_t"}},
    {"a_c_exact", {"anisotropy", "exact", "a_c"}},
    {"a_n_exact", {"anisotropy", "exact", "a_n"}},
    {"a_t_exact", {"anisotropy", "exact", "a_t"}},
    {"bulk_q_over_p", {"bulk", "q_over_p"}},
    {"bulk_solid_fraction", {"bulk", "solid_fraction"}},
    {"bulk_coordination", {"bulk", "coordination"}},
    {"bulk_coordination_backbone", {"bulk", "coordination_backbone"}},
    {"bulk_floating_fraction", {"bulk", "floating_fraction"}},
    {"bulk_a_c", {"bulk", "anisotropy", "a_c"}},
    {"bulk_a_n", {"bulk", "anisotropy", "a_n"}},
    {"bulk_a_t", {"bulk", "anisotropy", "a_t"}},
    {"bulk_harmonic_q_over_p", {"bulk", "anisotropy", "harmonic_q_over_p"}},
    {"bulk_alpha", {"bulk", "pdf", "alpha"}},
    {"bulk_beta", {"bulk", "pdf", "beta"}},
    {"bulk_asymmetry", {"bulk", "asymmetry"}},
    {"asymmetry_of_mean_stress", {"asymmetry_of_mean_stress"}},
    {"alpha", {"pdf", "alpha"}},
    {"beta", {"pdf", "beta"}},
    {"inertial_number", {"inertial_number"}},
    {"asymmetry", {"asymmetry"}},
    {"max_overlap", {"max_overlap"}},
    {"converged_fraction", {"converged_fraction"}},
    {"iterations_per_step", {"iterations_per_step"}},
};

/// Mean, standard deviation and standard error of a summary entry (a number: mean only).
struct Entry {
    double mean = NAN, std = NAN, sem = NAN;
};
Entry value_of(const nlohmann::json& j, const std::vector<std::string>& path) {
    const nlohmann::json* p = &j;
    const nlohmann::json* parent = &j;
    for (const auto& k : path) {
        if (!p->is_object() || !p->contains(k)) return {};
        parent = p;
        p = &(*p)[k];
    }
    if (p->is_number()) {  // a number, with its standard error beside it as NAME_sem (the PDF's α and β)
        const std::string sem = path.back() + "_sem";
        const bool has_sem = parent->contains(sem) && (*parent)[sem].is_number();
        return {p->get<double>(), NAN, has_sem ? (*parent)[sem].get<double>() : NAN};
    }
    auto number = [&](const char* k) { return p->contains(k) && (*p)[k].is_number() ? (*p)[k].get<double>() : NAN; };
    if (p->is_object()) return {number("mean"), number("std"), number("sem")};
    return {};
}

/// Writes results.csv and points.csv from the completed cases; returns how many were found.
std::size_t collect(const Options& o, const std::vector<Case>& cases) {
    const fs::path out(o.out);
    std::vector<std::string> head{"case", "set", "mu_r", "sides", "equivalent_mu_r", "inverse_sides", "seed",
                                  "particles", "strain", "wall_seconds"};
    for (const auto& q : quantities) {
        head.push_back(q.first);
        head.push_back(q.first + "_std");
        head.push_back(q.first + "_sem");
    }
    std::vector<std::string> rows;
    struct Point {
        Case c;
        std::map<std::string, Pooled> q;
        int runs = 0;
    };
    std::map<std::pair<std::string, double>, Point> points;
    std::size_t found = 0, missing = 0;
    for (const auto& c : cases) {
        const auto j = read_summary(out / "cases" / c.name);
        if (!j.is_object() || j.value("status", "") != "completed") {
            ++missing;
            continue;
        }
        ++found;
        std::string r = fmt::format("{},{},{},{},{:.10g},{:.10g},{},{},{},{:.6g}", c.name, c.set, c.mu_r, c.sides,
                                    c.equivalent_mu_r(), c.sides ? 1.0 / c.sides : 0.0, c.seed,
                                    j.value("particles", 0LL), j.value("strain", 0.0), j.value("wall_seconds", 0.0));
        auto& pt = points[{c.set, c.set == "disks" ? c.mu_r : double(c.sides)}];
        pt.c = c;
        ++pt.runs;
        for (const auto& q : quantities) {
            const auto e = value_of(j, q.second);
            r += fmt::format(",{:.10g},{:.10g},{:.10g}", e.mean, e.std, e.sem);
            // α and β have no time series: their spread is the seeds'
            const bool pdf = q.first.find("alpha") != std::string::npos || q.first.find("beta") != std::string::npos;
            pt.q[q.first].add(e.mean, pdf ? 0.0 : e.std, e.sem);
        }
        rows.push_back(r);
    }
    std::string text;
    for (std::size_t k = 0; k < head.size(); ++k) {
        if (k) text += ',';
        text += head[k];
    }
    text += "\n";
    for (const auto& r : rows) text += r + "\n";
    gouge::write_file_atomically(out / "results.csv", text);

    std::vector<std::string> phead{"set", "mu_r", "sides", "equivalent_mu_r", "inverse_sides", "runs"};
    for (const auto& q : quantities) {
        phead.push_back(q.first);
        phead.push_back(q.first + "_std");
        phead.push_back(q.first + "_sem");
    }
    text.clear();
    for (std::size_t k = 0; k < phead.size(); ++k) {
        if (k) text += ',';
        text += phead[k];
    }
    text += "\n";
    for (const auto& [key, pt] : points) {
        text += fmt::format("{},{},{},{:.10g},{:.10g},{}", pt.c.set, pt.c.mu_r, pt.c.sides, pt.c.equivalent_mu_r(),
                            pt.c.sides ? 1.0 / pt.c.sides : 0.0, pt.runs);
        for (const auto& q : quantities) {
            const auto& p = pt.q.at(q.first);
            text += fmt::format(",{:.10g},{:.10g},{:.10g}", p.mean(), p.std(), p.sem());
        }
        text += "\n";
    }
    gouge::write_file_atomically(out / "points.csv", text);
    fmt::print("collected {} of {} runs ({} missing) into {}/results.csv and points.csv\n", found, cases.size(),
               missing, out.string());
    return found;
}

fs::path default_shear_exe(const char* argv0) {
    std::error_code ec;
    fs::path self = fs::read_symlink("/proc/self/exe", ec);
    if (ec) self = fs::absolute(argv0);
    return self.parent_path() / "gouge-shear";
}

int run_all(const Options& o, const std::vector<Case>& cases) {
    using clock = std::chrono::steady_clock;
    std::vector<const Case*> todo;
    std::size_t done_before = 0;
    for (const auto& c : cases) {
        if (completed(fs::path(o.out) / "cases" / c.name))
            ++done_before;
        else
            todo.push_back(&c);
    }
    const int jobs = o.jobs > 0 ? o.jobs : std::max(1, static_cast<int>(sysconf(_SC_NPROCESSORS_ONLN)) / o.threads);
    fmt::print("gouge-reproduce {}: {} runs ({} already done, skipped), {} at a time; each in {}/cases/NAME\n",
               gouge::version_string, cases.size(), done_before, jobs, o.out);
    std::fflush(stdout);
    std::map<pid_t, std::pair<const Case*, clock::time_point>> running;
    std::size_t next = 0, finished = 0, failed = 0;
    const auto t0 = clock::now();
    double busy_seconds = 0.0;
    while ((next < todo.size() && !stop_requested) || !running.empty()) {
        while (!stop_requested && next < todo.size() && static_cast<int>(running.size()) < jobs) {
            const Case* c = todo[next++];
            running[start(o, *c)] = {c, clock::now()};
        }
        int status = 0;
        const pid_t pid = waitpid(-1, &status, 0);
        if (pid < 0) {
            if (errno == EINTR) {
                if (stop_requested)
                    for (auto& [p, c] : running) kill(p, SIGTERM);  // they write what they have and stop
                continue;
            }
            break;
        }
        auto it = running.find(pid);
        if (it == running.end()) continue;
        const Case& c = *it->second.first;
        const double seconds = std::chrono::duration<double>(clock::now() - it->second.second).count();
        busy_seconds += seconds;
        running.erase(it);
        ++finished;
        const int rc = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
        const auto j = read_summary(fs::path(o.out) / "cases" / c.name);
        const double elapsed = std::chrono::duration<double>(clock::now() - t0).count();
        const std::size_t left = todo.size() - finished;
        const double eta = left * (busy_seconds / finished) / jobs;
        if (rc == 0 && j.is_object()) {
            fmt::print("[{}/{}] {} in {}: q/p {:.3f}, nu {:.4f}; elapsed {}, about {} left\n", finished, todo.size(),
                       c.name, duration(seconds), value_of(j, {"q_over_p"}).mean,
                       value_of(j, {"solid_fraction"}).mean, duration(elapsed), duration(eta));
        } else if (stop_requested && rc == 130) {
            fmt::print("[{}/{}] {} interrupted after {}; its partial results stay in {}/cases/{}\n", finished,
                       todo.size(), c.name, duration(seconds), o.out, c.name);
        } else {
            ++failed;
            fmt::print("[{}/{}] {} FAILED (exit {}) after {}; see {}/cases/{}/log.txt\n", finished, todo.size(), c.name,
                       rc, duration(seconds), o.out, c.name);
        }
        std::fflush(stdout);
    }
    collect(o, cases);
    if (stop_requested) {
        fmt::print(stderr, "gouge-reproduce: interrupted; completed runs are kept, run the same command to go on\n");
        return 130;
    }
    if (failed > 0) {
        fmt::print(stderr, "gouge-reproduce: {} of {} runs failed (their logs say why)\n", failed, todo.size());
        return 3;
    }
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    Options o;
    CLI::App app("Runs the study's disk (mu_r) and polygon (n_s) shear cells with gouge-shear, then collects "
                 "results.csv and points.csv. Defaults are the study's: 7500 particles, strain 5, mu_s 0.4.",
                 "gouge-reproduce");
    gouge_cli::configure(app);
    using gouge_cli::number;
    app.add_option("--mu-r", o.mu_r, "rolling friction coefficients of the disk set, comma-separated ('' for none)");
    app.add_option("--sides", o.sides, "side counts of the polygon set, comma-separated ('' for none)");
    number(app, "seeds", o.seeds, "runs per point (seeds 1..K)", 1, 1000);
    number(app, "particles", o.particles, "particles per run", 2, 10000000);
    number(app, "strain", o.strain, "shear strain of each run (averages over its last half)", 1e-6, 1e3);
    number(app, "mu-s", o.mu_s, "sliding friction coefficient", 0.0, 1e6);
    number(app, "jobs", o.jobs, "runs at a time (0: cores / threads)", 0, 4096);
    number(app, "threads", o.threads, "NLGS threads of each run (gouge-shear --threads)", 1, 64);
    app.add_option("--out", o.out, "output directory");
    app.add_option("--gouge-shear", o.shear_exe, "the gouge-shear program (default: beside this one)");
    number(app, "overlap-correction", o.overlap_correction,
           "beta of every run's gap term beta g/h for overlaps (0: max(g,0)/h, overlaps drift to 10-25 % of d "
           "for squares and triangles over a strain of 2)", 0.0, 1.0);
    app.add_option("--cell", o.cell, "the cell of every run: the study's rough walls, or wall-free Lees-Edwards")
        ->check(CLI::IsMember({"walls", "lees-edwards"}));
    app.add_option("--shear-args", o.shear_args, "further gouge-shear options for every run, e.g. '--tol 1e-4'");
    app.add_flag("--list", o.list, "print one gouge-shear command per run (for GNU parallel or a job array) and stop")
        ->configurable(false);
    app.add_flag("--resume", o.resume, "continue an interrupted reproduction (what it does anyway: done runs are "
                                       "skipped, interrupted ones resumed)")
        ->configurable(false);
    app.add_flag("--collect", o.collect_only, "only collect the completed runs in --out into results.csv and points.csv")
        ->configurable(false);
    if (const auto status = gouge_cli::parse(app, argc, argv)) return *status;
    std::vector<Case> cases;
    try {
        if (o.out.empty()) throw gouge_cli::UsageError("--out: the output directory must not be empty");
        if (o.list && o.collect_only) throw gouge_cli::UsageError("--list and --collect exclude each other");
        if (o.shear_exe.empty()) o.shear_exe = default_shear_exe(argv[0]).string();
        o.shear_exe = fs::absolute(o.shear_exe).string();
        if (!o.collect_only && access(o.shear_exe.c_str(), X_OK) != 0)
            throw gouge_cli::UsageError("--gouge-shear: " + o.shear_exe + " is not an executable program");
        cases = make_cases(o);
        if (cases.empty()) throw gouge_cli::UsageError("no runs: both --mu-r and --sides are empty");
    } catch (const gouge_cli::UsageError& e) {
        fmt::print(stderr, "gouge-reproduce: error: {}\n", e.what());
        return 2;
    } catch (const gouge::Error& e) {
        fmt::print(stderr, "gouge-reproduce: error: {}\n", e.what());
        return 2;
    }
    try {
        if (o.list) {
            for (const auto& c : cases) {
                std::string line;
                for (const auto& a : command_of(o, c)) {
                    if (!line.empty()) line += ' ';
                    line += shell_quote(a);
                }
                fmt::print("{}\n", line);
            }
            return 0;
        }
        fs::create_directories(fs::path(o.out) / "cases");
        if (o.collect_only) return collect(o, cases) > 0 ? 0 : 3;
        nlohmann::json settings{{"mu_r", o.mu_r}, {"overlap_correction", o.overlap_correction}, {"sides", o.sides}, {"seeds", o.seeds}, {"particles", o.particles}, {"threads", o.threads},
                                {"strain", o.strain}, {"mu_s", o.mu_s}, {"shear_args", o.shear_args},
                                {"version", gouge::version_string}};
        gouge::write_file_atomically(fs::path(o.out) / "reproduce.json", settings.dump(2) + "\n");
        gouge::write_file_atomically(fs::path(o.out) / "config.toml", gouge_cli::config_text(app));
        struct sigaction sa {};
        sa.sa_handler = on_signal;  // no SA_RESTART: waitpid returns on a signal
        sigaction(SIGINT, &sa, nullptr);
        sigaction(SIGTERM, &sa, nullptr);
        return run_all(o, cases);
    } catch (const std::exception& e) {
        fmt::print(stderr, "gouge-reproduce: error: {}\n", e.what());
        return 3;
    }
}
