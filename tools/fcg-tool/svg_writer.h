// fcg-tool's SVG pictures: `grasp --svg` (one panel per grasp: the object, its
// four contacts and their force directions) and `faces --svg` (face ids).
//
// Every panel is a <g class="panel"> with
//   data-kind="grasp" | "object" (no grasp) | "faces"
//   data-view-right="x y z" data-view-up="x y z"   unit vectors, file axes
//   data-scale="s" data-origin="ox oy"
// so that a point p of the object (file coordinates) is drawn at
//   svg x = ox + s * (p . right),   svg y = oy - s * (p . up)
// (see svg_view.h for how the view is chosen). Inside a panel:
//   <path class="face" data-face="id">   one per face turned to the viewer
//       (back faces are not drawn), filled with flat shading; contact faces
//       tinted in their finger's colour
//   <circle class="contact" data-contact="1..4" data-face="id"
//       data-point="x y z">   (class "contact hidden" when its face is turned
//       away: drawn hollow on top, its arrow dashed); contacts in the order
//       of the JSON "contacts"
//   <path class="force" data-contact="k">   the force direction n_fi as an
//       arrow into the object whose tip is the contact; <line class="action">
//       its line of action through the object, dashed
//   <text class="face-id" data-face="id">   (faces --svg) at the centroid of
//       the face's largest convex piece
//   <text class="caption">   type, faces, Q, epsilon, mu, mesh
// data-point and the view attributes are exact (shortest round-trip
// decimals); drawing coordinates are rounded to 3 decimals. No timings, no
// locale: two runs write the same bytes.
#pragma once

#include <string>
#include <vector>

#include <fcg/fcg.h>

#include "face_info.h"
#include "grasp_report.h"
#include "svg_view.h"

namespace fcg::tool {

struct SvgObject {
    std::string name;
    std::vector<FaceInfo> faces;
    std::vector<Vec3> corners;  // every loop corner of every face
    double diagonal = 1;        // of the bounding box
};

SvgObject svg_object(const std::string &name, const fcg_object *obj);

// One panel per grasp of rep, or (no grasp) the object with rep.reason.
std::string grasp_svg(const SvgObject &obj, const GraspReport &rep);

// The object from the default view and from its opposite, each visible face
// labelled with its id.
std::string faces_svg(const SvgObject &obj);

}  // namespace fcg::tool
