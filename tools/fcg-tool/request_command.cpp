// fcg-tool request: ask a running fcgd over LCM for grasps and print its
// answer as `fcg-tool grasp` prints a plan of its own.
#include <lcm/lcm.h>
#include <limits.h>
#include <stdlib.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include <fcg/fcg.h>

#include "commands.h"
#include "fcgmsg_grasp_request_t.h"
#include "fcgmsg_grasp_response_t.h"
#include "grasp_report.h"
#include "grasp_response_decode.h"
#include "object_source.h"
#include "output_file.h"
#include "plan_args.h"
#include "svg_writer.h"
#include "utf8.h"

namespace fcg::tool {
namespace {

using Clock = std::chrono::steady_clock;

const char *status_name(int32_t s) {
    switch (s) {
        case FCGMSG_GRASP_RESPONSE_T_OK: return "OK";
        case FCGMSG_GRASP_RESPONSE_T_BAD_REQUEST: return "BAD_REQUEST";
        case FCGMSG_GRASP_RESPONSE_T_MESH_ERROR: return "MESH_ERROR";
        case FCGMSG_GRASP_RESPONSE_T_NO_GRASP: return "NO_GRASP";
        case FCGMSG_GRASP_RESPONSE_T_BUSY: return "BUSY";
        case FCGMSG_GRASP_RESPONSE_T_INTERNAL: return "INTERNAL";
        case FCGMSG_GRASP_RESPONSE_T_TOO_LARGE: return "TOO_LARGE";
        case FCGMSG_GRASP_RESPONSE_T_SHUTTING_DOWN: return "SHUTTING_DOWN";
    }
    return "unknown status";
}

// Replies are decoded here with every length checked (not by lcm-gen's
// decoder): a message on the reply channel that does not decode is reported,
// counted and ignored, and the wait for the genuine answer goes on.
struct Waiter {
    int64_t request_id = 0;
    std::string client_id;
    bool answered = false;
    fcgmsg::GraspResponse response;
    long undecodable = 0;
};

constexpr long kUndecodableShown = 10;  // a flood gets a count, not a line each

void on_response(const lcm_recv_buf_t *rbuf, const char *channel, void *user) {
    auto *w = static_cast<Waiter *>(user);
    if (w->answered) return;
    fcgmsg::GraspResponse m;
    const fcgmsg::GraspResponseDecode d = fcgmsg::decode_grasp_response(rbuf->data, rbuf->data_size, &m);
    if (!d.ok) {
        if (++w->undecodable <= kUndecodableShown)
            std::fprintf(stderr, "fcg-tool request: ignored a message on %s%s: %s\n", channel,
                         d.have_request_id && m.request_id == w->request_id ? " with this request's id" : "",
                         d.error.c_str());
        if (w->undecodable == kUndecodableShown)
            std::fprintf(stderr, "fcg-tool request: further messages on %s that do not decode are only counted\n",
                         channel);
        return;
    }
    if (m.request_id != w->request_id || m.client_id != w->client_id) return;
    w->response = std::move(m);
    w->answered = true;
}

// local_warnings: those of loading the mesh here, for an inline request
// (fcgd sees only the kept body's arrays); they come first, then fcgd's own.
GraspReport report_of_response(const std::string &mesh, double mu, const fcgmsg::GraspResponse &m,
                               const std::vector<std::string> &local_warnings) {
    GraspReport rep;
    rep.mesh = mesh;
    rep.mu = mu;
    rep.faces = static_cast<uint64_t>(m.num_faces);
    rep.warnings_known = true;
    rep.warnings = local_warnings;
    for (const std::string &w : m.warnings)
        if (std::find(rep.warnings.begin(), rep.warnings.end(), w) == rep.warnings.end()) rep.warnings.push_back(w);
    fcg_plan_stats &s = rep.stats;
    s.complete = m.search_complete ? 1 : 0;
    s.face_sets_total = static_cast<uint64_t>(m.face_sets_total);
    s.face_sets_examined = static_cast<uint64_t>(m.face_sets_examined);
    s.orientation_ok = static_cast<uint64_t>(m.orientation_ok);
    s.position_ok = static_cast<uint64_t>(m.position_ok);
    s.concurrent_ok = static_cast<uint64_t>(m.concurrent_ok);
    s.verification_rejected = static_cast<uint64_t>(m.verification_rejected);
    s.faces_excluded = static_cast<uint64_t>(m.faces_excluded);
    s.face_sets_evaluated = static_cast<uint64_t>(m.face_sets_evaluated);
    s.symmetry_order = static_cast<uint32_t>(m.symmetry_order);
    s.edge_margin = m.edge_margin;
    s.torque_scale = m.torque_scale;
    for (int k = 0; k < 3; ++k) s.center_of_mass[k] = m.center_of_mass[k];
    s.time_orientation_s = m.stage_time_s[0];
    s.time_position_s = m.stage_time_s[1];
    s.time_quality_s = m.stage_time_s[2];
    s.time_contacts_s = m.stage_time_s[3];
    s.time_verification_s = m.stage_time_s[4];
    s.time_total_s = m.compute_time_s;
    rep.reason = m.no_grasp_reason;
    for (const fcgmsg_grasp_t &g : m.grasps) {
        fcg_grasp o{};
        o.struct_size = sizeof o;
        o.type = static_cast<uint32_t>(g.type);
        o.force_closure = 1;  // fcgd sends only grasps that passed the check
        for (int c = 0; c < 4; ++c) {
            o.faces[c] = static_cast<uint32_t>(g.faces[c]);
            for (int k = 0; k < 3; ++k) {
                o.points[c][k] = g.contacts[c].point[k];
                o.normals[c][k] = g.contacts[c].normal[k];
                o.force_directions[c][k] = g.contacts[c].force_direction[k];
            }
            o.cone_half_angles[c] = g.contacts[c].cone_half_angle_rad;
        }
        o.quality = g.quality;
        o.q1 = g.q[0];
        o.q2 = g.q[1];
        o.q3 = g.q[2];
        o.epsilon = g.epsilon;
        o.regulus_offset = g.regulus_offset;
        rep.grasps.push_back(o);
    }
    return rep;
}

// The mesh to send: a path the daemon reads (made absolute: fcgd has a cwd of
// its own), or with --inline (and for the built-in example) the arrays of the
// body loaded here, and what loading it warned about.
bool fill_mesh(const std::string &mesh, bool send_inline, std::string &path, std::vector<double> &v,
               std::vector<int32_t> &t, std::vector<std::string> &warnings) {
    if (!mesh.empty() && !send_inline) {
        char abs[PATH_MAX];
        path = realpath(mesh.c_str(), abs) ? abs : mesh;
        return true;
    }
    ObjectSource src;
    if (!load_object(mesh, src)) return false;
    size_t nv = 0, nt = 0;
    fcg_object_mesh_vertices(nullptr, &nv, src.object, 0);
    fcg_object_mesh_triangles(nullptr, &nt, src.object, 0);
    v.resize(3 * nv);
    std::vector<uint32_t> tu(3 * nt);
    fcg_object_mesh_vertices(v.data(), &nv, src.object, nv);
    fcg_object_mesh_triangles(tu.data(), &nt, src.object, nt);
    t.assign(tu.begin(), tu.end());
    warnings = object_warnings(src.object);
    fcg_object_destroy(src.object);
    return true;
}

// The answer as fcg-tool grasp --svg draws it.
bool write_request_svg(const std::string &mesh, const GraspReport &rep, const std::string &file) {
    ObjectSource src;
    if (!load_object(mesh, src)) return false;
    const std::string text = grasp_svg(svg_object(src.name, src.object), rep);
    fcg_object_destroy(src.object);
    return write_output_file("request", file, text);
}

// --timeout and --retry: bounded, so that the conversion to clock ticks
// cannot overflow and a retry cannot flood the bus.
constexpr double kMaxWaitS = 86400, kMinRetryS = 0.01;

// A number of seconds up to kMaxWaitS, and more than 0 (min 0) or at least min.
bool parse_seconds(const std::string &flag, const std::string &text, double min, double &out) {
    if (!parse_number("request", flag, text, out)) return false;
    if ((min == 0 ? out > 0 : out >= min) && out <= kMaxWaitS) return true;
    if (min == 0)
        std::fprintf(stderr, "fcg-tool request: %s must be more than 0 and at most %g seconds, got '%s'\n",
                     flag.c_str(), kMaxWaitS, text.c_str());
    else
        std::fprintf(stderr, "fcg-tool request: %s must be from %g to %g seconds, got '%s'\n", flag.c_str(), min,
                     kMaxWaitS, text.c_str());
    return false;
}

// fcgd's rule (daemon/config.cpp): all its channel names fit LCM's limit,
// the longest being FCG_GRASP_RESPONSE + suffix; no fcgd runs with a longer
// suffix, so a request on one would only wait out --timeout.
constexpr std::size_t kMaxSuffix = LCM_MAX_CHANNEL_NAME_LENGTH - (sizeof "FCG_GRASP_RESPONSE" - 1);

bool check_suffix(const std::string &suffix) {
    if (suffix.size() <= kMaxSuffix) return true;
    std::fprintf(stderr,
                 "fcg-tool request: --channel-suffix '%s' makes channel names longer than LCM's limit of %d "
                 "(fcgd takes at most %zu characters)\n",
                 suffix.c_str(), LCM_MAX_CHANNEL_NAME_LENGTH, kMaxSuffix);
    return false;
}

}  // namespace

void request_usage() {
    std::puts("usage: fcg-tool request [MESH] [--mu 0.25] [--types ...] [--max-grasps N] [--edge-margin L]\n"
              "                        [--time-budget S] [--max-face-sets N] [--center-of-mass X,Y,Z]\n"
              "                        [--inline] [--json]\n"
              "                        [--lcm-url URL] [--channel-suffix S] [--timeout S] [--retry S] [--svg FILE]\n"
              "  Ask fcgd for grasps on MESH and print its answer like `fcg-tool grasp`. MESH is sent\n"
              "  as a path fcgd reads (made absolute), or with --inline as vertex and triangle arrays\n"
              "  (the built-in example always goes inline).\n"
              "  --mu, --types, --edge-margin, --time-budget, --max-face-sets, --center-of-mass: as in\n"
              "  fcg-tool grasp --help\n"
              "  --max-grasps N   at most N grasps (default 0: those of the best face set)\n"
              "  --lcm-url URL    LCM provider (default: LCM's own)\n"
              "  --channel-suffix S  the daemon's channel suffix (at most 45 characters, as fcgd)\n"
              "  --timeout S      give up after S seconds, 0 < S <= 86400 (default 10)\n"
              "  --retry S        send the request again (same id) every S seconds until answered,\n"
              "                   0.01..86400 (default 1)\n"
              "  --svg FILE       also write the picture `fcg-tool grasp --svg` draws (the mesh is loaded here)\n"
              "  A message on the reply channel that is not a well-formed grasp_response_t is ignored\n"
              "  with a line on stderr (the first 10; then only counted), and the wait goes on.\n"
              "  Exit codes: 0 grasps, 3 no force-closure grasp, 2 bad input or an error answer,\n"
              "  4 no answer within --timeout.");
}

int request_command(const std::vector<std::string> &args) {
    PlanArgs p;
    std::string url, suffix;
    double timeout = 10, retry = 1;
    uint64_t max_grasps = 0;
    bool send_inline = false, want_svg = false;
    std::string svg;
    const auto extra = [&](const std::string &flag, const std::function<bool(std::string &)> &value) -> int {
        std::string v;
        if (flag == "--inline") send_inline = true;
        else if (flag == "--lcm-url") return value(url) ? 1 : -1;
        else if (flag == "--channel-suffix") return value(suffix) && check_suffix(suffix) ? 1 : -1;
        else if (flag == "--timeout") return value(v) && parse_seconds(flag, v, 0, timeout) ? 1 : -1;
        else if (flag == "--retry") return value(v) && parse_seconds(flag, v, kMinRetryS, retry) ? 1 : -1;
        else if (flag == "--max-grasps") return value(v) && parse_count("request", flag, v, 0, 10000, max_grasps) ? 1 : -1;
        else if (flag == "--svg") return (want_svg = true, value(svg)) ? 1 : -1;
        else return 0;
        return 1;
    };
    switch (parse_plan_args("request", args, false, p, extra)) {
        case ArgsResult::kHelp: request_usage(); return kExitOk;
        case ArgsResult::kError: return kExitBadInput;
        case ArgsResult::kOk: break;
    }
    if (want_svg && !probe_output_file("request", svg)) return kExitBadInput;
    std::string path;
    std::vector<double> v;
    std::vector<int32_t> t;
    std::vector<std::string> local_warnings;
    if (!fill_mesh(p.mesh, send_inline, path, v, t, local_warnings)) return kExitBadInput;

    lcm_t *lcm = lcm_create(url.empty() ? nullptr : url.c_str());
    if (!lcm) {
        std::fprintf(stderr, "fcg-tool request: lcm_create failed for URL '%s'\n", url.empty() ? "(default)" : url.c_str());
        return kExitBadInput;
    }
    char host[128] = "host";
    gethostname(host, sizeof host - 1);
    Waiter w;
    w.client_id = std::string("fcg-tool:") + host + ":" + std::to_string(getpid());
    w.request_id = std::chrono::duration_cast<std::chrono::microseconds>(
                       std::chrono::system_clock::now().time_since_epoch()).count();
    const std::string reply = ("FCG_TOOL_REPLY_" + std::to_string(getpid()) + suffix).substr(0, 63);
    lcm_subscription_t *sub = lcm_subscribe(lcm, reply.c_str(), on_response, &w);

    std::vector<double *> vrows;
    std::vector<int32_t *> trows;
    for (size_t i = 0; i < v.size(); i += 3) vrows.push_back(&v[i]);
    for (size_t i = 0; i < t.size(); i += 3) trows.push_back(&t[i]);
    fcgmsg_grasp_request_t q{};
    q.request_id = w.request_id;
    q.client_id = const_cast<char *>(w.client_id.c_str());
    q.reply_channel = const_cast<char *>(reply.c_str());
    q.mesh_path = const_cast<char *>(path.c_str());
    q.num_vertices = static_cast<int32_t>(vrows.size());
    q.vertices = vrows.data();
    q.num_triangles = static_cast<int32_t>(trows.size());
    q.triangles = trows.data();
    q.mu = p.mu;
    q.max_grasps = static_cast<int32_t>(max_grasps);
    q.grasp_types = static_cast<int32_t>(p.types);
    q.edge_margin = p.margin;
    q.time_budget_s = p.budget;
    q.max_face_sets = static_cast<int64_t>(p.max_sets);
    q.has_center_of_mass = p.has_com ? 1 : 0;
    for (int k = 0; k < 3; ++k) q.center_of_mass[k] = p.com[k];
    const std::string request_channel = "FCG_GRASP_REQUEST" + suffix;

    const auto start = Clock::now();
    const auto deadline = start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(timeout));
    const auto every = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(retry));
    auto next_send = start;
    int exit_code = kExitOk;
    for (;;) {
        const auto now = Clock::now();
        if (w.answered && w.response.status == FCGMSG_GRASP_RESPONSE_T_BUSY) {
            w.answered = false;  // busy is not an answer: the retry below asks again
            if (next_send < now + every) next_send = now + every;
        }
        if (w.answered) break;
        if (now >= deadline) {
            std::fprintf(stderr,
                         "fcg-tool request: no answer from fcgd on %s within %g s: either none is running on this "
                         "--lcm-url and --channel-suffix, or its search takes longer (fcgd searches up to its "
                         "--max-time-budget, 60 s by default): give --time-budget S below --timeout, or a longer "
                         "--timeout\n",
                         request_channel.c_str(), timeout);
            exit_code = kExitNoAnswer;
            break;
        }
        if (now >= next_send) {
            q.utime = std::chrono::duration_cast<std::chrono::microseconds>(
                          std::chrono::system_clock::now().time_since_epoch()).count();
            fcgmsg_grasp_request_t_publish(lcm, request_channel.c_str(), &q);
            next_send = now + every;
        }
        const auto wake = std::min(next_send, deadline);
        lcm_handle_timeout(lcm, static_cast<int>(
            std::chrono::duration_cast<std::chrono::milliseconds>(wake - now).count() + 1));
    }
    if (w.answered) {
        const auto &m = w.response;
        const std::string name = p.mesh.empty() ? std::string(kExampleName) : p.mesh;
        if (m.status == FCGMSG_GRASP_RESPONSE_T_OK || m.status == FCGMSG_GRASP_RESPONSE_T_NO_GRASP) {
            const GraspReport rep = report_of_response(name, p.mu, m, local_warnings);
            // The picture draws the mesh as loaded here: the faces (and ids)
            // fcgd found, since both load it with the library's defaults.
            // The report first, as in grasp: a picture that cannot be
            // written does not lose the answer; the exit code says it failed.
            if (p.json) print_report_json(rep);
            else print_report_human(rep);
            if (rep.grasps.empty() && p.json)
                std::fprintf(stderr, "fcg-tool request: no force-closure grasp: %s\n",
                             terminal_text(rep.reason).c_str());
            exit_code = rep.grasps.empty() ? kExitNoGrasp : kExitOk;
            if (want_svg && !write_request_svg(p.mesh, rep, svg)) exit_code = kExitBadInput;
        } else {
            std::fprintf(stderr, "fcg-tool request: fcgd answered %s: %s\n", status_name(m.status),
                         terminal_text(m.status_message).c_str());
            exit_code = kExitBadInput;
        }
    }
    if (w.undecodable > 0)
        std::fprintf(stderr, "fcg-tool request: ignored %ld message%s on %s that did not decode as grasp_response_t\n",
                     w.undecodable, w.undecodable == 1 ? "" : "s", reply.c_str());
    lcm_unsubscribe(lcm, sub);
    lcm_destroy(lcm);
    return exit_code;
}

}  // namespace fcg::tool
