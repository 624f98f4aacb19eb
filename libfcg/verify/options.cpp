#include "verify/options.h"

#include <cmath>
#include <sstream>
#include <string>

#include "common/error.h"

namespace fcg::verify {
namespace {

[[noreturn]] void bad(const std::string &message) {
    fail(FCG_E_INVALID_ARGUMENT, "wrench-space test: " + message);
}

std::string contact_name(std::size_t i) { return "contact " + std::to_string(i); }

}  // namespace

void validate(const std::vector<Contact> &contacts, const WrenchOptions &options) {
    if (contacts.empty()) bad("no contacts given (need at least 1)");
    if (!std::isfinite(options.mu) || options.mu < 0.0) {
        std::ostringstream s;
        s << "friction coefficient mu must be finite and >= 0 (got " << options.mu << ")";
        bad(s.str());
    }
    if (options.cone_edges < kMinConeEdges || options.cone_edges > kMaxConeEdges) {
        bad("cone_edges must be in [" + std::to_string(kMinConeEdges) + ", " +
            std::to_string(kMaxConeEdges) + "] (got " + std::to_string(options.cone_edges) + ")");
    }
    if (!options.center.allFinite()) bad("centre of mass is not finite");
    if (!std::isfinite(options.torque_scale) || options.torque_scale <= 0.0) {
        std::ostringstream s;
        s << "torque_scale must be finite and > 0 (got " << options.torque_scale << ")";
        bad(s.str());
    }
    if (!std::isfinite(options.tolerance) || options.tolerance < 0.0) {
        std::ostringstream s;
        s << "tolerance must be finite and >= 0 (got " << options.tolerance << ")";
        bad(s.str());
    }
    for (std::size_t i = 0; i < contacts.size(); ++i) {
        const Contact &c = contacts[i];
        if (!c.point.allFinite()) bad(contact_name(i) + ": point is not finite");
        if (!c.normal.allFinite()) bad(contact_name(i) + ": normal is not finite");
        const double len = c.normal.norm();
        if (std::abs(len - 1.0) > kNormalUnitSlack) {
            std::ostringstream s;
            s << contact_name(i) << ": normal must be unit length (got length " << len << ")";
            bad(s.str());
        }
    }
}

}  // namespace fcg::verify
