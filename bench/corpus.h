// The benchmarks' corpus of generated solids, from 4 to 1,000 faces (see
// bench/README.md), shared by fcg-bench and fcg-verify-bench.
#pragma once

#include <string>
#include <vector>

#include "shapes.h"

namespace fcg::bench {

struct Item {
    std::string name;
    fcg::shapes::Mesh mesh;
    // fcg_plan_options.edge_margin; < 0: the library's default (2% of the
    // object's size), which leaves no room on the many small faces
    // of the large spheres.
    double edge_margin = -1;
};

// quick: only the objects up to 26 faces.
std::vector<Item> corpus(bool quick);

}  // namespace fcg::bench
