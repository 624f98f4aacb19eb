#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "capi/capi_common.h"
#include "capi/object_handle.h"
#include "common/text.h"
#include "fcg/score.h"
#include "pipeline/planner.h"
#include "polyhedron/nearest_face.h"
#include "verify/wrench_check.h"

using fcg::capi::guarded;
using fcg::capi::require;

namespace {

struct ScoreOptions {
    fcg::verify::WrenchOptions wrench;
    bool has_center_of_mass = false;
};

ScoreOptions read_options(const fcg_score_options *in) {
    require(in != nullptr, "fcg_score_options is NULL: fill one with fcg_score_options_init() and set mu");
    fcg::capi::check_struct_size(in, "fcg_score_options");
    fcg_score_options o;
    fcg_score_options_init(&o, sizeof o);
    FCG_COPY_FIELD(o, in, cone_edges);
    FCG_COPY_FIELD(o, in, mu);
    FCG_COPY_FIELD(o, in, center_of_mass);
    FCG_COPY_FIELD(o, in, torque_scale);
    FCG_COPY_FIELD(o, in, has_center_of_mass);
    if (std::isnan(o.mu)) fcg::fail(FCG_E_INVALID_ARGUMENT, "fcg_score_options.mu is not set (it has no default)");
    fcg::verify::WrenchOptions w;
    w.mu = o.mu;
    w.cone_edges = fcg::capi::cone_edges_field(o.cone_edges, "fcg_score_options.cone_edges");
    w.center = Eigen::Vector3d(o.center_of_mass[0], o.center_of_mass[1], o.center_of_mass[2]);
    w.torque_scale = o.torque_scale;
    ScoreOptions r;
    r.wrench = w;
    r.has_center_of_mass = fcg::capi::flag_field(o.has_center_of_mass, "fcg_score_options.has_center_of_mass");
    return r;
}

fcg_status score(fcg_contact_score *out, const std::vector<fcg::verify::Contact> &contacts,
                 const fcg::verify::WrenchOptions &w) {
    const fcg::verify::WrenchCheck check = fcg::verify::check_wrench_space(contacts, w);
    fcg_contact_score full{};
    full.struct_size = sizeof full;
    full.force_closure = check.force_closure ? 1 : 0;
    full.epsilon = check.epsilon;
    full.torque_scale = w.torque_scale;
    for (int k = 0; k < 3; ++k) full.center_of_mass[k] = w.center[k];
    fcg::capi::copy_out(out, full);
    return FCG_OK;
}

// Four points on obj, each snapped onto the face `faces` gives it (NULL:
// onto its nearest face), scored with obj's centre and torque scale.
fcg_status score_on_object(fcg_contact_score *out, uint32_t out_faces[4], const fcg_object *obj,
                           const double points[12], const uint32_t *given, const fcg_score_options *opts,
                           const std::string &fn) {
    require(out != nullptr, (fn + ": out is NULL").c_str());
    require(obj != nullptr, (fn + ": obj is NULL").c_str());
    require(points != nullptr, (fn + ": points is NULL").c_str());
    const ScoreOptions so = read_options(opts);
    auto w = so.wrench;
    const auto &poly = obj->poly;
    if (so.has_center_of_mass) {
        // The planner's limits, so any centre a plan accepts scores its grasps.
        if (const std::string why = fcg::pipeline::center_of_mass_problem(poly, w.center); !why.empty())
            fcg::fail(FCG_E_INVALID_ARGUMENT, "fcg_score_options." + why);
    } else {
        w.center = poly.center_of_mass;
    }
    w.torque_scale = fcg::polyhedron::largest_vertex_distance(poly, w.center);
    const double max_snap = 1e-3 * poly.length_scale;
    std::vector<fcg::verify::Contact> contacts(4);
    uint32_t faces[4];  // written out only once all four are on the object
    for (int i = 0; i < 4; ++i) {
        const Eigen::Vector3d p(points[3 * i], points[3 * i + 1], points[3 * i + 2]);
        if (!p.allFinite()) fcg::fail(FCG_E_INVALID_ARGUMENT, "point " + std::to_string(i) + " is not finite");
        if (given && given[i] >= poly.faces.size())
            fcg::fail(FCG_E_INVALID_ARGUMENT, "faces[" + std::to_string(i) + "] is " + std::to_string(given[i]) +
                                                  ", and the object has " + std::to_string(poly.faces.size()) +
                                                  " faces (ids 0 to " + std::to_string(poly.faces.size() - 1) + ")");
        const auto fp = given ? fcg::polyhedron::nearest_point_on_face(poly, given[i], p)
                              : fcg::polyhedron::nearest_face_point(poly, p);
        if (fp.distance > max_snap) {
            if (given)
                fcg::fail(FCG_E_INVALID_ARGUMENT, "point " + std::to_string(i) + " is " + fcg::number_text(fp.distance) +
                                                      " from face " + std::to_string(given[i]) +
                                                      ", the face given for it; it must lie on that face, within " +
                                                      fcg::number_text(max_snap));
            fcg::fail(FCG_E_INVALID_ARGUMENT, "point " + std::to_string(i) + " is " + fcg::number_text(fp.distance) +
                                                  " from the object's surface (nearest: face " +
                                                  std::to_string(fp.face) + "); points must lie on a face, within " +
                                                  fcg::number_text(max_snap));
        }
        contacts[i].point = fp.point;
        contacts[i].normal = poly.faces[fp.face].normal;
        faces[i] = fp.face;
    }
    const fcg_status st = score(out, contacts, w);
    if (out_faces) std::memcpy(out_faces, faces, sizeof faces);
    return st;
}

}  // namespace

extern "C" {

FCG_API fcg_status fcg_score_options_init(fcg_score_options *opts, size_t struct_size) {
    return guarded(nullptr, [&] {
        fcg_score_options d{};
        d.cone_edges = 8;
        d.mu = std::numeric_limits<double>::quiet_NaN();  // required: no default
        d.torque_scale = 1.0;
        fcg::capi::init_options(opts, struct_size, d, "fcg_score_options_init");
        return FCG_OK;
    });
}

FCG_API fcg_status fcg_score_contacts(fcg_contact_score *out, const double points[12], const double normals[12],
                                      const fcg_score_options *opts) {
    return guarded(nullptr, [&] {
        require(out != nullptr, "fcg_score_contacts: out is NULL");
        require(points != nullptr && normals != nullptr, "fcg_score_contacts: points or normals is NULL");
        const auto w = read_options(opts).wrench;
        std::vector<fcg::verify::Contact> contacts(4);
        for (int i = 0; i < 4; ++i) {
            contacts[i].point = Eigen::Vector3d(points[3 * i], points[3 * i + 1], points[3 * i + 2]);
            const Eigen::Vector3d n(normals[3 * i], normals[3 * i + 1], normals[3 * i + 2]);
            // Normalised here (scaled first: squares of 1e-160 or 1e160 under-
            // or overflow); a zero or non-finite normal is refused by the check.
            contacts[i].normal = n.allFinite() && n.stableNorm() > 0 ? Eigen::Vector3d(n.stableNormalized()) : n;
        }
        return score(out, contacts, w);
    });
}

FCG_API fcg_status fcg_score_contacts_on_object(fcg_contact_score *out, uint32_t out_faces[4], const fcg_object *obj,
                                                const double points[12], const fcg_score_options *opts) {
    return guarded(obj ? &obj->errors : nullptr, [&] {
        return score_on_object(out, out_faces, obj, points, nullptr, opts, "fcg_score_contacts_on_object");
    });
}

FCG_API fcg_status fcg_score_contacts_on_faces(fcg_contact_score *out, const fcg_object *obj, const double points[12],
                                               const uint32_t faces[4], const fcg_score_options *opts) {
    return guarded(obj ? &obj->errors : nullptr, [&] {
        if (faces == nullptr) fcg::fail(FCG_E_INVALID_ARGUMENT, "fcg_score_contacts_on_faces: faces is NULL");
        return score_on_object(out, nullptr, obj, points, faces, opts, "fcg_score_contacts_on_faces");
    });
}

}  // extern "C"
