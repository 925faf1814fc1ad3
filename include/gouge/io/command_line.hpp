#pragma once
// A small typed command-line parser for gouge's programs: --name value or
// --name=value, typed targets, range checks, --help. Every error is one
// sentence naming the option, thrown as UsageError (programs exit with 2).
#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <functional>
#include <map>
#include <ostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

namespace gouge {

/// A command-line mistake; what() is the one-line message.
class UsageError : public std::runtime_error {
public:
    explicit UsageError(const std::string& what) : std::runtime_error(what) {}
};


/// The comma-separated items of a list option's value, empty items kept
/// ("3,,4" gives "3", "", "4"; "3," gives "3", ""); an empty value has none.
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

/// Declares options bound to variables, then parses argv into them.
class CommandLine {
public:
    /// A parser for `program`, described by `summary` in --help.
    CommandLine(std::string program, std::string summary) : program_(std::move(program)), summary_(std::move(summary)) {}

    /// A real-valued option with an inclusive range [lo, hi].
    CommandLine& option(const std::string& name, double& target, const std::string& help, double lo = -INFINITY,
                        double hi = INFINITY) {
        return add(name, help, fmt_value(target), [&target, name, lo, hi](const std::string& v) {
            double x = 0.0;
            const auto* end = v.data() + v.size();
            const auto [p, ec] = std::from_chars(v.data(), end, x);
            if (ec != std::errc() || p != end || !std::isfinite(x))
                throw UsageError("--" + name + ": '" + v + "' is not a number");
            if (x < lo || x > hi)
                throw UsageError("--" + name + ": " + v + " is out of range [" + fmt_value(lo) + ", " + fmt_value(hi) + "]");
            target = x;
        });
    }

    /// An integer option with an inclusive range [lo, hi].
    template <class Int>
        requires std::is_integral_v<Int>
    CommandLine& option(const std::string& name, Int& target, const std::string& help, long long lo, long long hi) {
        return add(name, help, std::to_string(target), [&target, name, lo, hi](const std::string& v) {
            long long x = 0;
            const auto* end = v.data() + v.size();
            const auto [p, ec] = std::from_chars(v.data(), end, x);
            if (ec != std::errc() || p != end) throw UsageError("--" + name + ": '" + v + "' is not an integer");
            if (x < lo || x > hi)
                throw UsageError("--" + name + ": " + v + " is out of range [" + std::to_string(lo) + ", " +
                                 std::to_string(hi) + "]");
            target = static_cast<Int>(x);
        });
    }

    /// A string option; `allowed`, when not empty, lists its legal values.
    CommandLine& option(const std::string& name, std::string& target, const std::string& help,
                        std::vector<std::string> allowed = {}) {
        return add(name, help, target, [&target, name, allowed](const std::string& v) {
            if (!allowed.empty() && std::find(allowed.begin(), allowed.end(), v) == allowed.end()) {
                std::string list;
                for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
                throw UsageError("--" + name + ": '" + v + "' is not one of " + list);
            }
            target = v;
        });
    }

    /// A flag without a value.
    CommandLine& flag(const std::string& name, bool& target, const std::string& help) {
        flags_[name] = &target;
        help_.push_back({name, help, ""});
        return *this;
    }

    /// Parses argv; returns false when --help was asked (the help is printed to `out`).
    bool parse(int argc, const char* const* argv, std::ostream& out) {
        for (int k = 1; k < argc; ++k) {
            std::string a = argv[k];
            if (a == "--help" || a == "-h") {
                print_help(out);
                return false;
            }
            if (a.rfind("--", 0) != 0) {
                if (positional_ == nullptr || positional_given_)
                    throw UsageError("unexpected argument '" + a + "' (options start with --)");
                *positional_ = a;
                positional_given_ = true;
                continue;
            }
            std::string name = a.substr(2), value;
            const auto eq = name.find('=');
            const bool inline_value = eq != std::string::npos;
            if (inline_value) {
                value = name.substr(eq + 1);
                name = name.substr(0, eq);
            }
            if (auto f = flags_.find(name); f != flags_.end()) {
                if (inline_value) throw UsageError("--" + name + " takes no value");
                *f->second = true;
                continue;
            }
            const auto it = setters_.find(name);
            if (it == setters_.end()) throw UsageError("unknown option --" + name + " (see --help)");
            if (!inline_value) {
                if (k + 1 >= argc) throw UsageError("--" + name + " needs a value");
                value = argv[++k];
            }
            if (seen_.count(name)) throw UsageError("--" + name + " given twice");
            seen_[name] = true;
            it->second(value);
        }
        return true;
    }

    /// One positional argument (a file name, say), shown as NAME in the usage.
    CommandLine& positional(const std::string& name, std::string& target) {
        positional_ = &target;
        positional_name_ = name;
        return *this;
    }
    /// Whether the positional argument was given.
    [[nodiscard]] bool positional_given() const { return positional_given_; }

    /// Whether option `name` was given on the command line.
    [[nodiscard]] bool given(const std::string& name) const { return seen_.count(name) > 0; }

    /// Prints usage and every option with its default.
    void print_help(std::ostream& out) const {
        out << "usage: " << program_ << (positional_ ? " " + positional_name_ : std::string()) << " [options]\n" << summary_ << "\n\noptions:\n";
        for (const auto& h : help_) {
            std::string left = "  --" + h.name + (h.def.empty() && flags_.count(h.name) ? "" : " V");
            if (left.size() < 28) left.resize(28, ' ');
            out << left << ' ' << h.text;
            if (!flags_.count(h.name)) out << " (default " << h.def << ")";
            out << '\n';
        }
        out << "  --help                       this text\n";
    }

private:
    struct Help {
        std::string name, text, def;
    };
    static std::string fmt_value(double x) {
        std::ostringstream o;
        o << x;
        return o.str();
    }
    CommandLine& add(const std::string& name, const std::string& help, const std::string& def,
                     std::function<void(const std::string&)> set) {
        setters_[name] = std::move(set);
        help_.push_back({name, help, def});
        return *this;
    }
    std::string program_, summary_;
    std::map<std::string, std::function<void(const std::string&)>> setters_;
    std::map<std::string, bool*> flags_;
    std::map<std::string, bool> seen_;
    std::vector<Help> help_;
    std::string* positional_ = nullptr;
    std::string positional_name_;
    bool positional_given_ = false;
};

}  // namespace gouge
