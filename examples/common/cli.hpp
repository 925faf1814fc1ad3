#pragma once
// What gouge's programs share on their command lines, on CLI11 (Debian's
// libcli11-dev; a well-kept parser with typed options, validators, --help and
// TOML/INI configuration files, which code of ours would do less well):
//   - number(): a typed option whose value must be a finite number in
//     [lo, hi], with one-line messages naming the option;
//   - parse(): a bad option becomes one line "PROGRAM: error: ..." on stderr
//     and exit status 2; --help prints the help and exit status 0;
//   - --config FILE reads options from a TOML file (what the command line
//     gives wins), and config_text() gives a run's effective options as
//     such a file (the programs write it as DIR/config.toml), so that `--config DIR/config.toml --out NEW` repeats it.
#include <cmath>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

namespace gouge_cli {

/// A command-line mistake found after parsing (options that contradict each
/// other); what() is the one-line message. Programs exit with 2.
class UsageError : public std::runtime_error {
public:
    explicit UsageError(const std::string& what) : std::runtime_error(what) {}
};

/// The comma-separated items of a list option's value, empty items kept
/// ("3,,4" gives "3", "", "4"); an empty value has none.
inline std::vector<std::string> comma_items(const std::string& text) {
    std::vector<std::string> items;
    if (text.empty()) return items;
    for (std::size_t at = 0;;) {
        const std::size_t comma = text.find(',', at);
        items.push_back(text.substr(at, comma == std::string::npos ? std::string::npos : comma - at));
        if (comma == std::string::npos) return items;
        at = comma + 1;
    }
}

/// A validator: the value is a finite number in [lo, hi].
inline CLI::Validator in_range(double lo, double hi) {
    return CLI::Validator(
        [lo, hi](std::string& v) -> std::string {
            double x = 0.0;
            if (!CLI::detail::lexical_cast(v, x) || !std::isfinite(x)) return fmt::format("'{}' is not a number", v);
            if (x < lo || x > hi) return fmt::format("{} is out of range [{}, {}]", v, lo, hi);
            return {};
        },
        fmt::format("in [{}, {}]", lo, hi));
}

/// An option bound to `target` (a number) whose value must lie in [lo, hi].
template <class T>
CLI::Option* number(CLI::App& app, const std::string& name, T& target, const std::string& help, double lo, double hi) {
    return app.add_option("--" + name, target, help)->check(in_range(lo, hi));
}

/// A new application with gouge's conventions: defaults shown in --help and
/// given by config_text(), --config FILE (TOML) when `with_config`.
inline void configure(CLI::App& app, bool with_config = true) {
    app.option_defaults()->always_capture_default();
    app.get_formatter()->column_width(34);
    if (with_config) {
        app.set_config("--config", "", "read options from this TOML file (a run's config.toml repeats it); "
                       "the command line's options win");
        app.allow_config_extras(CLI::config_extras_mode::error);  // an unknown key is a mistake, not a comment
    }
}

/// Parses argv: nothing (go on), or the exit status to return at once.
inline std::optional<int> parse(CLI::App& app, int argc, char** argv) {
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        std::string what = e.what();
        for (char& c : what)
            if (c == '\n') c = ' ';
        fmt::print(stderr, "{}: error: {}\n", app.get_name(), what);
        return 2;
    }
    return std::nullopt;
}

/// The effective options as TOML: every option that a config file may set,
/// defaults included, each with its help as a comment.
inline std::string config_text(const CLI::App& app) { return app.config_to_str(true, true); }

}  // namespace gouge_cli
