// What `fcg-tool grasp` prints, from whichever source: a plan made here
// (fcg_plan_result) or an answer of fcgd (fcg-tool request). One printer for
// both, human or JSON.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <fcg/fcg.h>

namespace fcg::tool {

struct GraspReport {
    std::string mesh;  // as named on the command line, or the built-in example
    double mu = 0;
    uint64_t faces = 0;
    fcg_plan_stats stats{};  // only the fields printed are used
    std::string reason;      // why no grasp ("" when there are grasps)
    std::vector<fcg_grasp> grasps;
    // The library's warnings on loading the mesh (a body dropped, a unit the
    // file declared...), here or in fcgd (its answer's warnings).
    bool warnings_known = false;
    std::vector<std::string> warnings;
    // How the mesh was loaded and the grasps verified, for a plan made here
    // (check reads them back); unknown for an answer of fcgd.
    bool options_known = false;
    fcg_load_options load{};
    uint32_t cone_edges = 0;
};

GraspReport report_of_plan(const std::string &mesh, const fcg_load_options &load, const fcg_plan_options &plan,
                           const fcg_object *obj, const fcg_plan_result *r);

void print_report_json(const GraspReport &rep);
void print_report_human(const GraspReport &rep);

const char *grasp_type_name(uint32_t type);

}  // namespace fcg::tool
