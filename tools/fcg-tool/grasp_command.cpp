// fcg-tool grasp: plan four-finger force-closure grasps and print them.
#include <unistd.h>

#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include <fcg/fcg.h>

#include "commands.h"
#include "grasp_report.h"
#include "load_args.h"
#include "object_source.h"
#include "output_file.h"
#include "plan_args.h"
#include "search_progress.h"
#include "svg_writer.h"

namespace fcg::tool {

void grasp_usage() {
    std::puts("usage: fcg-tool grasp [MESH] [--mu 0.25] [--types concurrent,flat-pencil,regulus] [--top K]\n"
              "                      [--edge-margin L] [--time-budget S] [--max-face-sets N] [--threads N] [--json]\n"
              "                      [--center-of-mass X,Y,Z] [--cone-edges N] [--no-symmetry] [--progress]\n"
              "                      [--svg FILE] [load options]\n"
              "  Plan four-finger force-closure grasps (Prado & Suarez 2005) on MESH (default: the\n"
              "  built-in example). Every grasp printed passed a wrench-space force-closure check.\n"
              "  --mu             friction coefficient (default 0.25)\n"
              "  --types          grasp types wanted (default all)\n"
              "  --top K          grasps for the best K face sets, 1..1000000 (default 1)\n"
              "  --edge-margin L  contacts stay L >= 0 inside their faces (default 2% of the object's size: twice its largest centroid-vertex distance)\n"
              "  --time-budget S  stop searching after S seconds; --max-face-sets N after N face sets\n"
              "  --center-of-mass X,Y,Z  the object's centre of mass in the file's coordinates (default:\n"
              "                   the volume centroid, uniform density); torques are taken about it\n"
              "  --cone-edges N   edges of the friction cones the verification inscribes, 3..64 (default 8)\n"
              "  --no-symmetry    evaluate every face set; by default one set per orbit of the object's\n"
              "                   rotation symmetries is evaluated and the others get its rotated\n"
              "                   result (the same grasps, up to which symmetric copy is printed)\n"
              "  --json           one JSON document\n"
              "  --svg FILE       also write a picture of the grasps: one panel per grasp, the object\n"
              "                   shaded in an orthographic view, contacts numbered 1-4 as in --json,\n"
              "                   arrows along the force directions into the object, lines of action\n"
              "                   dashed, contacts on faces turned away hollow. The view is the one of\n"
              "                   12 fixed directions (azimuth 35+60k deg about +z, elevation +-30 deg)\n"
              "                   that shows the most contacts, then spreads them most (grasps on one\n"
              "                   face set share it). With no grasp: the object and the reason. Its\n"
              "                   data- attributes map the drawing back to file coordinates (README).\n"
              "                   Written to a new temporary file beside FILE, then renamed; FILE is\n"
              "                   checked before planning; '-' is refused (stdout has the report).\n"
              "  --progress       report the search's progress on stderr (the default when stderr is a terminal)\n"
              "  Ctrl-C stops the search early and prints the best grasps of the face sets examined so far\n"
              "  (\"complete\": false in the JSON); a second Ctrl-C kills the process.\n"
              "  Exit codes: 0 grasps found, 3 no force-closure grasp (the reason is printed), 2 bad input.");
    std::fputs(kLoadOptionsHelp, stdout);
}

int grasp_command(const std::vector<std::string> &args) {
    PlanArgs p;
    LoadArgs load;
    std::string svg;
    bool want_svg = false, progress = false, symmetry = true;
    const auto extra = [&](const std::string &flag, const std::function<bool(std::string &)> &value) {
        if (const int taken = parse_load_option("grasp", flag, value, load)) return taken;
        if (flag == "--progress") {
            progress = true;
            return 1;
        }
        if (flag == "--no-symmetry") {
            symmetry = false;
            return 1;
        }
        if (flag != "--svg") return 0;
        want_svg = true;
        return value(svg) ? 1 : -1;
    };
    switch (parse_plan_args("grasp", args, true, p, extra)) {
        case ArgsResult::kHelp: grasp_usage(); return kExitOk;
        case ArgsResult::kError: return kExitBadInput;
        case ArgsResult::kOk: break;
    }
    const std::string &mesh = p.mesh;
    const double mu = p.mu;
    if (want_svg && !probe_output_file("grasp", svg)) return kExitBadInput;
    ObjectSource src;
    if (!load_object(mesh, src, &load.options)) return kExitBadInput;
    fcg_plan_options o;
    fcg_plan_options_init(&o, sizeof o);
    o.mu = mu;
    o.grasp_types = p.types;
    o.max_face_sets_returned = static_cast<uint32_t>(p.top);
    o.edge_margin = p.margin;
    o.time_budget_s = p.budget;
    o.threads = static_cast<uint32_t>(p.threads);
    o.max_face_sets = p.max_sets;
    o.use_symmetry = symmetry ? 1 : 0;
    o.cone_edges = static_cast<uint32_t>(p.cone_edges);
    o.has_center_of_mass = p.has_com ? 1 : 0;
    for (int k = 0; k < 3; ++k) o.center_of_mass[k] = p.com[k];
    fcg_plan_result *r = nullptr;
    fcg_status planned;
    {
        SearchWatch watch("grasp", progress || isatty(STDERR_FILENO) == 1, 0.25, p.max_sets, p.budget);
        watch.attach(o);
        planned = fcg_plan_grasps(&r, src.object, &o);
        fcg_plan_stats stats{};
        stats.struct_size = sizeof stats;
        if (planned == FCG_OK) fcg_plan_result_stats(&stats, r);
        watch.finish(stats);
    }
    if (planned != FCG_OK) {
        std::fprintf(stderr, "fcg-tool grasp: %s\n", fcg_last_error());
        fcg_object_destroy(src.object);
        return kExitBadInput;
    }
    const GraspReport rep = report_of_plan(src.name, load.options, o, src.object, r);
    // The report first, so that a picture that cannot be written (a full
    // disk) does not lose a long search's grasps; the exit code says it failed.
    if (p.json) print_report_json(rep);
    else print_report_human(rep);
    const size_t ng = rep.grasps.size();
    if (ng == 0 && p.json) std::fprintf(stderr, "fcg-tool grasp: no force-closure grasp: %s\n", rep.reason.c_str());
    const bool drawn = !want_svg || write_output_file("grasp", svg, grasp_svg(svg_object(src.name, src.object), rep));
    fcg_plan_result_destroy(r);
    fcg_object_destroy(src.object);
    if (!drawn) return kExitBadInput;
    return ng ? kExitOk : kExitNoGrasp;
}

}  // namespace fcg::tool
