// fcg-tool check: score given contact sets on an object (force closure and
// epsilon), e.g. the output of fcg-tool grasp --json, or a grasp of your own.
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include <fcg/fcg.h>

#include "commands.h"
#include "json_reader.h"
#include "json_writer.h"
#include "load_args.h"
#include "object_source.h"
#include "plan_args.h"
#include "utf8.h"

namespace fcg::tool {
namespace {

// CONTACTS.json is read whole; larger files are refused (grasp --json writes
// about 1.5 KB a grasp, so this is thousands of grasps).
constexpr off_t kMaxContactsBytes = 16 << 20;
constexpr const char *kTooLarge = "larger than the limit of 16 MiB";

// The contents of a regular file of at most kMaxContactsBytes; else false with
// the reason in `error`. Opened without blocking (a FIFO is refused, not
// waited on) and checked on the open descriptor.
bool read_contacts_file(const std::string &path, std::string &text, std::string &error) {
    const int fd = open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0) {
        error = std::string("cannot open: ") + std::strerror(errno);
        return false;
    }
    struct stat st;
    if (fstat(fd, &st) != 0) error = std::string("cannot stat: ") + std::strerror(errno);
    else if (S_ISDIR(st.st_mode)) error = "is a directory";
    else if (!S_ISREG(st.st_mode)) error = "not a regular file";
    else if (st.st_size > kMaxContactsBytes) error = kTooLarge;
    if (!error.empty()) {
        close(fd);
        return false;
    }
    // The file may grow after fstat: stop one byte past the limit.
    text.reserve(static_cast<size_t>(st.st_size));
    char chunk[65536];
    while (error.empty() && text.size() <= static_cast<size_t>(kMaxContactsBytes)) {
        const ssize_t n = read(fd, chunk, sizeof chunk);
        if (n > 0) text.append(chunk, static_cast<size_t>(n));
        else if (n == 0) break;
        else if (errno != EINTR) error = std::string("cannot read: ") + std::strerror(errno);
    }
    close(fd);
    if (error.empty() && text.size() > static_cast<size_t>(kMaxContactsBytes)) error = kTooLarge;
    return error.empty();
}

const char *kind_name(JsonValue::Kind k) {
    switch (k) {
        case JsonValue::Kind::kNull: return "null";
        case JsonValue::Kind::kBool: return "a boolean";
        case JsonValue::Kind::kNumber: return "a number";
        case JsonValue::Kind::kString: return "a string";
        case JsonValue::Kind::kArray: return "an array";
        case JsonValue::Kind::kObject: return "an object";
    }
    return "something else";
}

bool read_point(const JsonValue &v, double out[3]) {
    if (v.kind != JsonValue::Kind::kArray || v.array.size() != 3) return false;
    for (int k = 0; k < 3; ++k) {
        if (v.array[k].kind != JsonValue::Kind::kNumber) return false;
        out[k] = v.array[k].number;
    }
    return true;
}

// Four contacts -> 12 doubles; accepts an array of contacts or an object with "contacts".
// The four points, and the four faces when every contact names one
// ("face", as grasp --json writes it): has_faces says so.
bool read_contacts(const JsonValue &g, double points[12], uint32_t faces[4], bool &has_faces, std::string &error) {
    const JsonValue *list = g.kind == JsonValue::Kind::kArray ? &g : g.find("contacts");
    if (!list || list->kind != JsonValue::Kind::kArray || list->array.size() != 4) {
        error = "a grasp needs \"contacts\": an array of exactly four contacts";
        return false;
    }
    int named = 0;
    for (int c = 0; c < 4; ++c) {
        const JsonValue &contact = list->array[c];
        const JsonValue *p = contact.kind == JsonValue::Kind::kArray ? &contact : contact.find("point");
        if (!p || !read_point(*p, points + 3 * c)) {
            error = "contact " + std::to_string(c) + " needs \"point\": [x, y, z]";
            return false;
        }
        const JsonValue *f = contact.kind == JsonValue::Kind::kObject ? contact.find("face") : nullptr;
        if (!f) continue;
        if (f->kind != JsonValue::Kind::kNumber || !(f->number >= 0 && f->number <= 4294967295.0) ||
            f->number != std::floor(f->number)) {
            error = "contact " + std::to_string(c) + ": \"face\" must be a face id (a whole number >= 0)";
            return false;
        }
        faces[c] = static_cast<uint32_t>(f->number);
        ++named;
    }
    if (named != 0 && named != 4) {
        error = "either every contact names its \"face\" or none does (" + std::to_string(named) + " of 4 do)";
        return false;
    }
    has_faces = named == 4;
    return true;
}

}  // namespace

void check_usage() {
    std::puts("usage: fcg-tool check [MESH] CONTACTS.json [--mu M] [--center-of-mass X,Y,Z] [--cone-edges N]\n"
              "                      [--json] [load options]\n"
              "  Score contact sets on MESH (default: the built-in example; a grasp --json output\n"
              "  whose \"mesh\" names another mesh needs MESH): each point is snapped\n"
              "  to its nearest face (whose inward normal it takes) and the four contacts are\n"
              "  checked in wrench space (friction cones of --cone-edges edges, torques about the\n"
              "  centre of mass divided by its largest vertex distance). CONTACTS.json is the output of\n"
              "  fcg-tool grasp --json, one grasp {\"contacts\": [{\"point\": [x, y, z]}, ...]}, or an\n"
              "  array of four contacts. mu, the centre of mass, the cone edges and the load options\n"
              "  come from the command line, else from the document (\"mu\", \"center_of_mass\",\n"
              "  \"cone_edges\", \"load\": what grasp --json records), else the defaults (volume\n"
              "  centroid, 8 edges, as fcg-tool grasp loads); mu has none: give --mu when the document\n"
              "  has no \"mu\". A contact's \"face\" (as grasp --json writes it) is the face its point\n"
              "  is scored on, else its nearest face; a document whose \"faces\" (the face count it was\n"
              "  planned on, a whole number) is not the mesh's has its points scored on their nearest\n"
              "  faces, with a warning.\n"
              "  CONTACTS.json must be a regular file of at most 16 MiB of strict JSON (RFC 8259: no\n"
              "  key twice in an object, no trailing comma); a leading UTF-8 byte order mark is skipped.\n"
              "  Exit codes: 0 every set is force closure, 3 some set is not, 2 bad input.");
    std::fputs(kLoadOptionsHelp, stdout);
}

int check_command(const std::vector<std::string> &args) {
    std::vector<std::string> positional;
    bool json = false, com_given = false, edges_given = false;
    double mu = NAN, com[3] = {0, 0, 0};
    uint64_t cone_edges = 8;
    LoadArgs load;
    for (size_t i = 0; i < args.size(); ++i) {
        const std::string &a = args[i];
        auto value = [&](std::string &v) { return take_value("check", args, i, v); };
        std::string v;
        if (a == "--json") json = true;
        else if (a == "--help" || a == "-h") { check_usage(); return kExitOk; }
        else if (a == "--mu") {
            if (!value(v) || !parse_at_least_zero("check", a, v, kMuMeaning, mu)) return kExitBadInput;
        } else if (a == "--center-of-mass") {
            if (!value(v) || !parse_point("check", a, v, com)) return kExitBadInput;
            com_given = true;
        } else if (a == "--cone-edges") {
            if (!value(v) || !parse_count("check", a, v, 3, 64, cone_edges)) return kExitBadInput;
            edges_given = true;
        } else if (const int taken = parse_load_option("check", a, value, load)) {
            if (taken < 0) return kExitBadInput;
        } else if (!a.empty() && a[0] == '-') {
            std::fprintf(stderr, "fcg-tool check: unknown option '%s' (see fcg-tool check --help)\n", a.c_str());
            return kExitBadInput;
        } else positional.push_back(a);
    }
    if (positional.empty() || positional.size() > 2) {
        std::fprintf(stderr, "fcg-tool check: give [MESH] CONTACTS.json (see fcg-tool check --help)\n");
        return kExitBadInput;
    }
    const std::string contacts_path = positional.back();
    std::string text, error;
    if (!read_contacts_file(contacts_path, text, error)) {
        std::fprintf(stderr, "fcg-tool check: %s: %s\n", terminal_text(contacts_path).c_str(), error.c_str());
        return kExitBadInput;
    }
    JsonValue doc;
    if (!parse_json(text, doc, error)) {
        std::fprintf(stderr, "fcg-tool check: %s: not valid JSON: %s\n", terminal_text(contacts_path).c_str(), error.c_str());
        return kExitBadInput;
    }
    if (std::isnan(mu)) {
        const JsonValue *m = doc.find("mu");
        if (!m) {
            std::fprintf(stderr, "fcg-tool check: no friction coefficient: pass --mu or put \"mu\" in the document\n");
            return kExitBadInput;
        }
        if (m->kind != JsonValue::Kind::kNumber) {
            std::fprintf(stderr, "fcg-tool check: %s: \"mu\" must be a number, got %s\n", terminal_text(contacts_path).c_str(),
                         kind_name(m->kind));
            return kExitBadInput;
        }
        mu = m->number;
    }
    std::vector<const JsonValue *> grasps;
    if (const JsonValue *list = doc.find("grasps"); list && list->kind == JsonValue::Kind::kArray) {
        for (const auto &g : list->array) grasps.push_back(&g);
    } else {
        grasps.push_back(&doc);
    }
    if (grasps.empty()) {
        std::fprintf(stderr, "fcg-tool check: %s holds no grasp to check\n", terminal_text(contacts_path).c_str());
        return kExitBadInput;
    }

    // No MESH: the built-in example, unless the document (grasp --json
    // output) says it was planned on another mesh, which is then asked for:
    // its contacts would only be reported far from the example's surface.
    if (positional.size() == 1)
        if (const JsonValue *m = doc.find("mesh");
            m && m->kind == JsonValue::Kind::kString && m->string != kExampleName) {
            std::fprintf(stderr,
                         "fcg-tool check: %s was planned on the mesh '%s' (its \"mesh\"): give that mesh, "
                         "fcg-tool check MESH %s\n",
                         terminal_text(contacts_path).c_str(), terminal_text(m->string).c_str(),
                         terminal_text(contacts_path).c_str());
            return kExitBadInput;
        }
    // What the document says of how it was planned, where the command line is silent.
    if (const JsonValue *l = doc.find("load")) {
        fcg_load_options recorded;
        fcg_load_options_init(&recorded, sizeof recorded);
        if (!read_load_object(*l, recorded, error)) {
            std::fprintf(stderr, "fcg-tool check: %s: %s\n", terminal_text(contacts_path).c_str(), error.c_str());
            return kExitBadInput;
        }
        apply_given(load, recorded);
        load.options = recorded;
    }
    if (const JsonValue *c = doc.find("center_of_mass"); c && !com_given) {
        if (!read_point(*c, com)) {
            std::fprintf(stderr, "fcg-tool check: %s: \"center_of_mass\" must be [x, y, z]\n", terminal_text(contacts_path).c_str());
            return kExitBadInput;
        }
        com_given = true;
    }
    if (const JsonValue *e = doc.find("cone_edges"); e && !edges_given) {
        if (e->kind != JsonValue::Kind::kNumber || !(e->number >= 3 && e->number <= 64) ||
            e->number != std::floor(e->number)) {
            std::fprintf(stderr, "fcg-tool check: %s: \"cone_edges\" must be a whole number from 3 to 64\n",
                         terminal_text(contacts_path).c_str());
            return kExitBadInput;
        }
        cone_edges = static_cast<uint64_t>(e->number);
    }
    // The face count the document was planned on (grasp --json's "faces";
    // a single grasp's "faces" is its four face ids), checked before loading.
    const JsonValue *planned_faces = doc.find("faces");
    if (planned_faces && planned_faces->kind == JsonValue::Kind::kArray) planned_faces = nullptr;
    if (planned_faces && (planned_faces->kind != JsonValue::Kind::kNumber || !(planned_faces->number >= 0) ||
                          planned_faces->number != std::floor(planned_faces->number))) {
        char got[64];
        if (planned_faces->kind == JsonValue::Kind::kNumber) std::snprintf(got, sizeof got, "%.17g", planned_faces->number);
        else std::snprintf(got, sizeof got, "%s", kind_name(planned_faces->kind));
        std::fprintf(stderr,
                     "fcg-tool check: %s: \"faces\" must be the face count of the mesh it was planned on (a whole "
                     "number), got %s\n",
                     terminal_text(contacts_path).c_str(), got);
        return kExitBadInput;
    }
    ObjectSource src;
    if (!load_object(positional.size() == 2 ? positional[0] : "", src, &load.options)) return kExitBadInput;
    // Planned on a mesh of another face count, the document names faces of
    // that mesh: its contacts go to their nearest faces here.
    bool faces_are_this_mesh = true;
    if (planned_faces) {
        size_t count = 0;
        fcg_object_face_count(&count, src.object);
        if (planned_faces->number != static_cast<double>(count)) {
            faces_are_this_mesh = false;
            std::fprintf(stderr,
                         "fcg-tool check: warning: %s was planned on a mesh of %.17g faces (its \"faces\"), and %s has "
                         "%zu: the faces its contacts name are not this mesh's; each point is scored on its nearest "
                         "face instead\n",
                         terminal_text(contacts_path).c_str(), planned_faces->number, terminal_text(src.name).c_str(),
                         count);
        }
    }
    fcg_score_options o;
    fcg_score_options_init(&o, sizeof o);
    o.mu = mu;
    o.cone_edges = static_cast<uint32_t>(cone_edges);
    o.has_center_of_mass = com_given ? 1 : 0;
    for (int k = 0; k < 3; ++k) o.center_of_mass[k] = com[k];
    JsonWriter j;
    j.begin_object();
    j.key("fcg_version").value(fcg_version_string());
    j.key("mesh").value(src.name);
    j.key("mu").value(mu);
    j.key("cone_edges").value(cone_edges);
    j.key("load");
    write_load_object(j, load.options);
    j.key("results").begin_array();
    bool all_fc = true;
    int status = kExitOk;
    for (size_t g = 0; g < grasps.size() && status == kExitOk; ++g) {
        double points[12];
        uint32_t faces[4];
        bool has_faces = false;
        if (!read_contacts(*grasps[g], points, faces, has_faces, error)) {
            std::fprintf(stderr, "fcg-tool check: grasp %zu: %s\n", g, error.c_str());
            status = kExitBadInput;
            break;
        }
        has_faces = has_faces && faces_are_this_mesh;
        fcg_contact_score s{};
        s.struct_size = sizeof s;
        // On the faces the document names (a planned grasp's): a contact on
        // an edge is then scored on the face it was planned on.
        fcg_status scored = has_faces ? fcg_score_contacts_on_faces(&s, src.object, points, faces, &o)
                                      : fcg_score_contacts_on_object(&s, faces, src.object, points, &o);
        if (scored == FCG_E_INVALID_ARGUMENT && has_faces) {
            // The faces named do not hold the points (the document was
            // planned on another mesh, or with other load options): their
            // nearest faces, then, saying so.
            const std::string why = fcg_object_last_error(src.object);
            scored = fcg_score_contacts_on_object(&s, faces, src.object, points, &o);
            if (scored == FCG_OK)
                std::fprintf(stderr,
                             "fcg-tool check: warning: grasp %zu: %s; scored each point on its nearest face "
                             "instead (was it planned on another mesh, or with other load options?)\n",
                             g, terminal_text(why).c_str());
        }
        if (scored != FCG_OK) {
            std::fprintf(stderr, "fcg-tool check: grasp %zu: %s\n", g, fcg_last_error());
            status = kExitBadInput;
            break;
        }
        all_fc = all_fc && s.force_closure;
        if (json) {
            j.begin_object();
            j.key("faces").begin_array();
            for (uint32_t f : faces) j.value(static_cast<uint64_t>(f));
            j.end_array();
            j.key("force_closure").value(s.force_closure != 0);
            j.key("epsilon").value(s.epsilon);
            j.key("torque_scale").value(s.torque_scale);
            j.key("center_of_mass").vec3(s.center_of_mass);
            j.end_object();
        } else {
            std::printf("grasp %zu: faces %u %u %u %u: %s, epsilon %.6g\n", g, faces[0], faces[1], faces[2], faces[3],
                        s.force_closure ? "force closure" : "NOT force closure", s.epsilon);
        }
    }
    j.end_array();
    j.end_object();
    if (status == kExitOk && json) std::fputs(j.str().c_str(), stdout);
    fcg_object_destroy(src.object);
    if (status != kExitOk) return status;
    return all_fc ? kExitOk : kExitNoGrasp;
}

}  // namespace fcg::tool
