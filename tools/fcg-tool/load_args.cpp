#include "load_args.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "json_reader.h"
#include "json_writer.h"
#include "number_text.h"
#include "plan_args.h"

namespace fcg::tool {

namespace {

constexpr double kPi = 3.14159265358979323846;
// The library's ranges (fcg_load_options), checked here so that the
// message names the option the user typed.
// (The angle's bound is 0.1 rad without --fit-face-planes, checked when
// the mesh is loaded: the flag may come after the angle, or from check's
// document.)
constexpr double kMaxCoplanarAngleRad = 1.0, kMaxRelative = 1e-2;
enum : unsigned {
    kGivenAngle = 1,
    kGivenDistance = 2,
    kGivenWeld = 4,
    kGivenBodies = 8,
    kGivenRisky = 16,
    kGivenFit = 32
};

bool in_range(const char *cmd, const std::string &flag, const std::string &text, double lo, double hi,
              const char *what, double &out) {
    if (!parse_number(cmd, flag, text, out)) return false;
    if (out >= lo && out <= hi) return true;
    std::fprintf(stderr, "fcg-tool %s: %s must be %s from %g to %g, got '%s'\n", cmd, flag.c_str(), what, lo, hi,
                 text.c_str());
    return false;
}

}  // namespace

LoadArgs::LoadArgs() { fcg_load_options_init(&options, sizeof options); }

const char *const kLoadOptionsHelp =
    "  Loading the mesh (fcg_load_options; grasp --json records them under \"load\", and check\n"
    "  loads the mesh the same way, each option given on its command line aside):\n"
    "  --coplanar-angle DEG      triangles whose normals differ by less than DEG degrees may\n"
    "                            form one face (default 0.0573 = 1e-3 rad; at most 5.7295779\n"
    "                            = 0.1 rad, or 57.2957 = 1 rad with --fit-face-planes): raise it,\n"
    "                            and --coplanar-distance, for a scanned or tessellated part whose\n"
    "                            flat sides come out as many faces (fcg-tool faces)\n"
    "  --coplanar-distance REL   largest distance of a face's corner from its plane, relative to\n"
    "                            the bounding-box diagonal (default 1e-6, at most 1e-2)\n"
    "  --fit-face-planes         judge each triangle against the plane fitted to its face, not\n"
    "                            against the face's first triangle: for a noisy scan, with the\n"
    "                            distance above its noise and the angle above its triangles' tilt\n"
    "                            (say --coplanar-distance 3e-3 --coplanar-angle 30)\n"
    "  --weld-tolerance REL      corners closer than REL of the diagonal are one (default 1e-9,\n"
    "                            at most 1e-2; 0: exact duplicates only)\n"
    "  --one-body                refuse a mesh of several bodies (default: keep the largest, warn)\n"
    "  --allow-risky-formats     also read formats whose assimp importers are unsafe on\n"
    "                            malformed files (LWO, MD2/3/5, Blender, ...): trusted files only\n";

int parse_load_option(const char *cmd, const std::string &flag, const std::function<bool(std::string &)> &value,
                      LoadArgs &out) {
    std::string v;
    fcg_load_options &o = out.options;
    bool ok;
    unsigned field = 0;
    if (flag == "--coplanar-angle") {
        field = kGivenAngle;
        double deg = 0;
        ok = value(v) && in_range(cmd, flag, v, 0, kMaxCoplanarAngleRad * 180 / kPi, "a number of degrees", deg);
        o.coplanar_angle_rad = std::min(deg * kPi / 180, kMaxCoplanarAngleRad);
    } else if (flag == "--coplanar-distance") {
        field = kGivenDistance;
        ok = value(v) && in_range(cmd, flag, v, 0, kMaxRelative, "a fraction of the diagonal", o.coplanar_distance);
    } else if (flag == "--weld-tolerance") {
        field = kGivenWeld;
        ok = value(v) && in_range(cmd, flag, v, 0, kMaxRelative, "a fraction of the diagonal", o.weld_tolerance);
    } else if (flag == "--one-body") {
        field = kGivenBodies;
        o.bodies = FCG_BODIES_REJECT;
        ok = true;
    } else if (flag == "--allow-risky-formats") {
        field = kGivenRisky;
        o.flags |= FCG_LOAD_ALLOW_RISKY_FORMATS;
        ok = true;
    } else if (flag == "--fit-face-planes") {
        field = kGivenFit;
        o.flags |= FCG_LOAD_FIT_FACE_PLANES;
        ok = true;
    } else {
        return 0;
    }
    out.given_fields |= field;
    return ok ? 1 : -1;
}

void apply_given(const LoadArgs &cli, fcg_load_options &into) {
    const fcg_load_options &o = cli.options;
    if (cli.given_fields & kGivenAngle) into.coplanar_angle_rad = o.coplanar_angle_rad;
    if (cli.given_fields & kGivenDistance) into.coplanar_distance = o.coplanar_distance;
    if (cli.given_fields & kGivenWeld) into.weld_tolerance = o.weld_tolerance;
    if (cli.given_fields & kGivenBodies) into.bodies = o.bodies;
    if (cli.given_fields & kGivenRisky) into.flags |= FCG_LOAD_ALLOW_RISKY_FORMATS;
    if (cli.given_fields & kGivenFit) into.flags |= FCG_LOAD_FIT_FACE_PLANES;
}

bool read_load_object(const JsonValue &load, fcg_load_options &out, std::string &error) {
    if (load.kind != JsonValue::Kind::kObject) {
        error = "\"load\" must be an object";
        return false;
    }
    struct Number {
        const char *key;
        double *field;
        double max;
    };
    for (const Number &n : {Number{"coplanar_angle_rad", &out.coplanar_angle_rad, kMaxCoplanarAngleRad},
                            Number{"coplanar_distance", &out.coplanar_distance, kMaxRelative},
                            Number{"weld_tolerance", &out.weld_tolerance, kMaxRelative}}) {
        const JsonValue *v = load.find(n.key);
        if (!v) continue;
        if (v->kind != JsonValue::Kind::kNumber || !(v->number >= 0 && v->number <= n.max)) {
            error = std::string("\"load\": \"") + n.key + "\" must be a number from 0 to " + shortest_text(n.max);
            return false;
        }
        *n.field = v->number;
    }
    if (const JsonValue *b = load.find("bodies")) {
        if (b->kind == JsonValue::Kind::kString && b->string == "largest") out.bodies = FCG_BODIES_LARGEST;
        else if (b->kind == JsonValue::Kind::kString && b->string == "one") out.bodies = FCG_BODIES_REJECT;
        else {
            error = "\"load\": \"bodies\" must be \"largest\" or \"one\"";
            return false;
        }
    }
    struct Flag {
        const char *key;
        uint32_t bit;
    };
    for (const Flag &f : {Flag{"allow_risky_formats", FCG_LOAD_ALLOW_RISKY_FORMATS},
                          Flag{"fit_face_planes", FCG_LOAD_FIT_FACE_PLANES}}) {
        const JsonValue *r = load.find(f.key);
        if (!r) continue;
        if (r->kind != JsonValue::Kind::kBool) {
            error = std::string("\"load\": \"") + f.key + "\" must be true or false";
            return false;
        }
        if (r->boolean) out.flags |= f.bit;
        else out.flags &= ~f.bit;
    }
    // (An angle above 0.1 rad without fit_face_planes is refused when the
    // mesh is loaded, once check's command line has had its say.)
    return true;
}

void write_load_object(JsonWriter &j, const fcg_load_options &o) {
    j.begin_object();
    j.key("coplanar_angle_rad").value(o.coplanar_angle_rad);
    j.key("coplanar_distance").value(o.coplanar_distance);
    j.key("weld_tolerance").value(o.weld_tolerance);
    j.key("bodies").value(o.bodies == FCG_BODIES_REJECT ? "one" : "largest");
    j.key("allow_risky_formats").value((o.flags & FCG_LOAD_ALLOW_RISKY_FORMATS) != 0);
    j.key("fit_face_planes").value((o.flags & FCG_LOAD_FIT_FACE_PLANES) != 0);
    j.end_object();
}

}  // namespace fcg::tool
