#include "verify/wrench_check.h"

#include "common/text.h"

#include "verify/hull_margin.h"
#include "verify/origin_depth.h"
#include "verify/wrenches.h"

namespace fcg::verify {
namespace {

// The fast path answers only when epsilon exceeds the tolerance by this
// much (on top of the margin for its own accuracy that it adds itself), so
// the force-closure decision near the boundary is always qhull's.
constexpr double kFastPathSlack = 1e-9;

std::string format_epsilon(double eps) { return number_text(eps, 3); }

}  // namespace

WrenchCheck check_wrench_space(const std::vector<Contact> &contacts, const WrenchOptions &options) {
    const WrenchMatrix w = contact_wrenches(contacts, options);  // validates
    WrenchCheck out;
    out.wrench_count = static_cast<int>(w.cols());

    // Most grasps worth checking are well inside closure: the nearest facet
    // alone, certified, gives epsilon at a fraction of the full hull's cost.
    // A certified depth above the tolerance also means the wrenches span R^6
    // (they hold a ball), so the flat test below could not have refused them.
    if (const auto depth = certified_origin_depth(w, options.tolerance + kFastPathSlack)) {
        out.force_closure = true;
        out.epsilon = depth->depth;
        out.facet_count = depth->facets;
        return out;
    }

    // The flat test uses the same tolerance as the margin test, so it only
    // rejects sets the margin test would reject anyway (see origin_margin()).
    const HullMargin hull = origin_margin(w, options.tolerance);
    switch (hull.status) {
    case HullMargin::Status::flat:
        out.reason = "wrenches do not span R^6 (" + hull.detail + ")";
        return out;
    case HullMargin::Status::failed:
        // Not seen in testing; reported as not force closure so that a grasp
        // we could not verify is never passed as verified.
        out.reason = "wrench hull could not be built (" + hull.detail + ")";
        return out;
    case HullMargin::Status::ok:
        break;
    }
    out.epsilon = hull.margin;
    out.facet_count = hull.facets;
    out.force_closure = hull.margin > options.tolerance;
    if (!out.force_closure) {
        out.reason = hull.margin >= 0.0 ? "origin within tolerance of the wrench hull boundary (epsilon = " +
                                             format_epsilon(hull.margin) + ")"
                                       : "origin outside the wrench hull (epsilon = " +
                                             format_epsilon(hull.margin) + ")";
    }
    return out;
}

}  // namespace fcg::verify
