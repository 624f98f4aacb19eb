#include "polyhedron/surface_hint.h"

#include <cmath>

#include "common/text.h"

namespace fcg::polyhedron {

std::string surface_hint(const SurfaceSteps &s) {
    std::string hint;
    // The spacing of floats at the largest coordinate, against the part's size.
    const double spacing =
        s.floats && s.largest_coordinate > 0 ? std::ldexp(1.0, std::ilogb(s.largest_coordinate) - 23) : 0;
    const bool spaced_out = s.diagonal > 0 && spacing > 1e-4 * s.diagonal;
    if (spaced_out)
        hint += "; its coordinates reach " + number_text(s.largest_coordinate, 6) +
                ", where the 32-bit floats assimp reads are " + number_text(spacing, 3) + " apart (" +
                number_text(spacing / s.diagonal, 3) +
                " of the part's size), so nearby corners may have become one: move the part nearer its file's "
                "origin";
    if (s.weld_broke_it)
        hint += "; welding joined corners closer than " + number_text(s.weld_distance, 3) + " (weld_tolerance " +
                number_text(s.weld_tolerance, 3) +
                " of the diagonal): a part that thin in places needs a smaller weld_tolerance";
    if (s.degenerate_triangles && !spaced_out)  // else the spacing made them
        hint += "; " + std::to_string(s.degenerate_triangles) +
                " triangles thinner than 1e-12 of the squared diagonal were dropped as degenerate first: a part "
                "that thin in places cannot be loaded";
    return hint;
}

}  // namespace fcg::polyhedron
