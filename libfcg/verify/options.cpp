#include "verify/options.h"

#include <cmath>
#include <string>

#include "common/error.h"
#include "common/text.h"

namespace fcg::verify {
namespace {

[[noreturn]] void bad(const std::string &message) {
    fail(FCG_E_INVALID_ARGUMENT, "wrench-space test: " + message);
}

constexpr double kMaxLeverArm = 1e8;

std::string contact_name(std::size_t i) { return "contact " + std::to_string(i); }

}  // namespace

void validate(const std::vector<Contact> &contacts, const WrenchOptions &options) {
    if (contacts.empty()) bad("no contacts given (need at least 1)");
    if (!std::isfinite(options.mu) || options.mu < 0.0)
        bad("friction coefficient mu must be finite and >= 0 (got " + number_text(options.mu) + ")");
    if (options.cone_edges < kMinConeEdges || options.cone_edges > kMaxConeEdges) {
        bad("cone_edges must be in [" + std::to_string(kMinConeEdges) + ", " +
            std::to_string(kMaxConeEdges) + "] (got " + std::to_string(options.cone_edges) + ")");
    }
    if (!options.center.allFinite()) bad("centre of mass is not finite");
    if (!std::isfinite(options.torque_scale) || options.torque_scale <= 0.0)
        bad("torque_scale must be finite and > 0 (got " + number_text(options.torque_scale) + ")");
    if (!std::isfinite(options.tolerance) || options.tolerance < 0.0)
        bad("tolerance must be finite and >= 0 (got " + number_text(options.tolerance) + ")");
    for (std::size_t i = 0; i < contacts.size(); ++i) {
        const Contact &c = contacts[i];
        if (!c.point.allFinite()) bad(contact_name(i) + ": point is not finite");
        if (!c.normal.allFinite()) bad(contact_name(i) + ": normal is not finite");
        const double len = c.normal.norm();
        if (std::abs(len - 1.0) > kNormalUnitSlack)
            bad(contact_name(i) + ": normal must be unit length (got length " + number_text(len) + ")");
        // Torques of such arms swamp the forces past what a hull in
        // doubles resolves (epsilon came out 0 instead of an error).
        const double arm = ((c.point - options.center) / options.torque_scale).norm();
        if (!(arm <= kMaxLeverArm))
            bad(contact_name(i) + ": its distance from the centre of mass is " + number_text(arm) +
                " torque_scales (at most " + number_text(kMaxLeverArm) +
                "): give a torque_scale near the object's size, e.g. the largest distance from the centre to a "
                "vertex");
    }
}

}  // namespace fcg::verify
