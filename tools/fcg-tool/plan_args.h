// The planning options `fcg-tool grasp` and `fcg-tool request` share, and
// their parsing (messages name the command).
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <fcg/fcg.h>

namespace fcg::tool {

struct PlanArgs {
    std::string mesh;
    bool json = false;
    double mu = 0.25, margin = -1, budget = 0;  // margin < 0: the library's default (no --edge-margin)
    uint64_t top = 1, threads = 0, max_sets = 0;  // --top and --threads: grasp only
    uint32_t types = FCG_GRASP_ALL;
    bool has_com = false;  // --center-of-mass X,Y,Z
    double com[3] = {0, 0, 0};
    uint64_t cone_edges = 8;  // --cone-edges: grasp only (fcgd's requests have no such field)
};

enum class ArgsResult { kOk, kHelp, kError };

// Called for an option the shared parser does not take; value() fetches its
// argument (printing the error when it is missing). Returns 1 when it took
// the option, 0 when it does not know it, -1 on an error it printed.
using ExtraOption = std::function<int(const std::string &flag, const std::function<bool(std::string &)> &value)>;

// local_plan: also take --top, --threads and --cone-edges (planning in this process).
ArgsResult parse_plan_args(const char *cmd, const std::vector<std::string> &args, bool local_plan, PlanArgs &out,
                           const ExtraOption &extra);

// The argument of the option args[i] into v, i moved onto it; false, after
// printing "<option> needs a value", when there is none.
bool take_value(const char *cmd, const std::vector<std::string> &args, size_t &i, std::string &v);

bool parse_number(const char *cmd, const std::string &flag, const std::string &text, double &out);
// A whole number from min to max.
// A number >= 0 (--mu, --time-budget), so that the message names the option
// and says what it is (`what`) rather than the library's field.
bool parse_at_least_zero(const char *cmd, const std::string &flag, const std::string &text, const char *what,
                         double &out);
constexpr const char *kMuMeaning = "a friction coefficient >= 0 (0: frictionless)";
bool parse_count(const char *cmd, const std::string &flag, const std::string &text, double min, double max,
                 uint64_t &out);
// "X,Y,Z": three finite numbers.
bool parse_point(const char *cmd, const std::string &flag, const std::string &text, double out[3]);

}  // namespace fcg::tool
