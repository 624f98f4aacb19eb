#include "plan_args.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace fcg::tool {

bool take_value(const char *cmd, const std::vector<std::string> &args, size_t &i, std::string &v) {
    if (i + 1 >= args.size()) {
        std::fprintf(stderr, "fcg-tool %s: %s needs a value\n", cmd, args[i].c_str());
        return false;
    }
    v = args[++i];
    return true;
}

namespace {

// Plain decimal notation: [+-] digits [. digits] [e [+-] digits], no spaces,
// no hex, no inf or nan (strtod alone takes " 0.25", "0x1p-3" and "inf").
bool decimal_syntax(const std::string &t) {
    size_t i = 0, digits = 0;
    auto is_digit = [&](size_t k) { return k < t.size() && t[k] >= '0' && t[k] <= '9'; };
    if (i < t.size() && (t[i] == '+' || t[i] == '-')) ++i;
    while (is_digit(i)) ++i, ++digits;
    if (i < t.size() && t[i] == '.') {
        ++i;
        while (is_digit(i)) ++i, ++digits;
    }
    if (digits == 0) return false;
    if (i < t.size() && (t[i] == 'e' || t[i] == 'E')) {
        ++i;
        if (i < t.size() && (t[i] == '+' || t[i] == '-')) ++i;
        if (!is_digit(i)) return false;
        while (is_digit(i)) ++i;
    }
    return i == t.size();
}

}  // namespace

bool parse_number(const char *cmd, const std::string &flag, const std::string &text, double &out) {
    if (!decimal_syntax(text)) {
        std::fprintf(stderr, "fcg-tool %s: %s needs a number, got '%s'\n", cmd, flag.c_str(), text.c_str());
        return false;
    }
    errno = 0;
    out = std::strtod(text.c_str(), nullptr);
    // ERANGE is also an underflow (5e-324, 1e-400): that value stands, as
    // rounded; only an overflow is refused.
    if (!std::isfinite(out)) {
        std::fprintf(stderr, "fcg-tool %s: %s is out of range, got '%s'\n", cmd, flag.c_str(), text.c_str());
        return false;
    }
    return true;
}

bool parse_count(const char *cmd, const std::string &flag, const std::string &text, double min, double max,
                 uint64_t &out) {
    // Digits only: a count written as 1e1 or 2.0 is refused, and one above
    // 2^53 is not rounded by passing through a double.
    size_t i = text.size() > 0 && text[0] == '+' ? 1 : 0;
    bool digits = i < text.size();
    for (size_t k = i; k < text.size(); ++k) digits = digits && text[k] >= '0' && text[k] <= '9';
    errno = 0;
    const unsigned long long v = digits ? std::strtoull(text.c_str() + i, nullptr, 10) : 0;
    // (The bounds are whole numbers of at most 1e18, exact as doubles.)
    if (!digits || errno == ERANGE || v < static_cast<unsigned long long>(min) ||
        v > static_cast<unsigned long long>(max)) {
        std::fprintf(stderr, "fcg-tool %s: %s must be a whole number from %.0f to %.0f, got '%s'\n", cmd,
                     flag.c_str(), min, max, text.c_str());
        return false;
    }
    out = v;
    return true;
}

bool parse_at_least_zero(const char *cmd, const std::string &flag, const std::string &text, const char *what,
                         double &out) {
    if (!parse_number(cmd, flag, text, out)) return false;
    if (out >= 0) return true;
    std::fprintf(stderr, "fcg-tool %s: %s must be %s, got '%s'\n", cmd, flag.c_str(), what, text.c_str());
    return false;
}

bool parse_point(const char *cmd, const std::string &flag, const std::string &text, double out[3]) {
    std::size_t start = 0;
    for (int k = 0; k < 3; ++k) {
        const std::size_t comma = text.find(',', start);
        const bool last = k == 2;
        if ((comma == std::string::npos) != last) {
            std::fprintf(stderr, "fcg-tool %s: %s needs three numbers X,Y,Z, got '%s'\n", cmd, flag.c_str(),
                         text.c_str());
            return false;
        }
        const std::string part = text.substr(start, last ? std::string::npos : comma - start);
        if (!parse_number(cmd, flag, part, out[k])) return false;
        start = comma + 1;
    }
    return true;
}

namespace {

bool parse_types(const char *cmd, const std::string &text, uint32_t &mask) {
    mask = 0;
    std::size_t start = 0;
    while (start <= text.size()) {
        const std::size_t comma = text.find(',', start);
        const std::string t = text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
        if (t == "concurrent") mask |= FCG_GRASP_CONCURRENT;
        else if (t == "flat-pencil") mask |= FCG_GRASP_FLAT_PENCIL;
        else if (t == "regulus") mask |= FCG_GRASP_REGULUS;
        else if (t == "all") mask |= FCG_GRASP_ALL;
        else {
            std::fprintf(stderr, "fcg-tool %s: unknown grasp type '%s' (concurrent, flat-pencil, regulus)\n", cmd,
                         t.c_str());
            return false;
        }
        if (comma == std::string::npos) break;
        start = comma + 1;
    }
    return true;
}

}  // namespace

ArgsResult parse_plan_args(const char *cmd, const std::vector<std::string> &args, bool local_plan, PlanArgs &out,
                           const ExtraOption &extra) {
    for (size_t i = 0; i < args.size(); ++i) {
        const std::string &a = args[i];
        auto value = [&](std::string &v) { return take_value(cmd, args, i, v); };
        std::string v;
        bool ok = true;
        if (a == "--json") out.json = true;
        else if (a == "--help" || a == "-h") return ArgsResult::kHelp;
        else if (a == "--mu")
            ok = value(v) && parse_at_least_zero(cmd, a, v, kMuMeaning, out.mu);
        else if (a == "--edge-margin")  // leaving it out gives the library's default
            ok = value(v) && parse_at_least_zero(cmd, a, v, "a length >= 0 (leave it out for the default)", out.margin);
        else if (a == "--time-budget")
            ok = value(v) && parse_at_least_zero(cmd, a, v, "a number of seconds >= 0 (0: no budget)", out.budget);
        else if (a == "--top" && local_plan) ok = value(v) && parse_count(cmd, a, v, 1, 1e6, out.top);
        else if (a == "--threads" && local_plan) ok = value(v) && parse_count(cmd, a, v, 0, 4096, out.threads);
        else if (a == "--cone-edges" && local_plan) ok = value(v) && parse_count(cmd, a, v, 3, 64, out.cone_edges);
        else if (a == "--center-of-mass") ok = (out.has_com = value(v)) && parse_point(cmd, a, v, out.com);
        else if (a == "--max-face-sets") ok = value(v) && parse_count(cmd, a, v, 0, 1e18, out.max_sets);
        else if (a == "--types") ok = value(v) && parse_types(cmd, v, out.types);
        else if (!a.empty() && a[0] == '-') {
            const int taken = extra ? extra(a, value) : 0;
            if (taken == 0)
                std::fprintf(stderr, "fcg-tool %s: unknown option '%s' (see fcg-tool %s --help)\n", cmd, a.c_str(),
                             cmd);
            ok = taken == 1;
        } else if (out.mesh.empty()) out.mesh = a;
        else {
            std::fprintf(stderr, "fcg-tool %s: one mesh at a time (got '%s' and '%s')\n", cmd, out.mesh.c_str(),
                         a.c_str());
            ok = false;
        }
        if (!ok) return ArgsResult::kError;
    }
    return ArgsResult::kOk;
}

}  // namespace fcg::tool
