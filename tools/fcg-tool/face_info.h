// One face of an fcg_object as the public C API gives it: inward normal,
// area, boundary loops (outer first, then holes), convex pieces and input
// triangles. Shared by `fcg-tool faces` and the SVG pictures.
#pragma once

#include <cstdint>
#include <vector>

#include <fcg/fcg.h>

namespace fcg::tool {

struct FaceInfo {
    double normal[3];
    double area;
    std::vector<std::vector<double>> loops;   // each: 3n doubles
    std::vector<std::vector<double>> pieces;  // each: 3n doubles
    std::vector<uint32_t> triangles;
};

FaceInfo face_info(const fcg_object *obj, size_t f);

}  // namespace fcg::tool
