// A bounds-checked decoder of fcgmsg.grasp_response_t (with its grasp_t and
// contact_t), for our LCM clients (fcg-tool request, fcgd-bench, the memq
// test harness) in place of lcm-gen 1.3.1's generated C decoder, which
// trusts array lengths and string terminators: anyone who can publish on a
// reply channel could otherwise crash or confuse the client.
//
// What it refuses: a wrong fingerprint, a message shorter than its fields, a
// negative num_grasps or one whose grasps do not fit the bytes left (the
// same for num_warnings, at 5 bytes for the shortest string), a string
// length below 1 or past the end, a string whose only NUL is not its last
// byte, and bytes left over after the last field (LCM appends nothing; a type
// with more fields has another fingerprint). It does not judge the values
// (status, non-finite numbers, face ids): that is the client's job. A
// boolean byte other than 0 reads as true, as lcm-gen's decoders read it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "fcgmsg_grasp_t.h"  // plain values (fixed arrays, no pointers)

namespace fcgmsg {

// The fields of grasp_response_t (lcmtypes/grasp_response_t.lcm), owning.
struct GraspResponse {
    int64_t request_id = 0;
    int64_t utime = 0;
    std::string client_id, daemon_id;
    int32_t status = 0;
    std::string status_message;
    int32_t num_faces = 0;
    double center_of_mass[3] = {0, 0, 0};
    double torque_scale = 0;
    double edge_margin = 0;
    std::vector<fcgmsg_grasp_t> grasps;  // num_grasps of them
    int64_t face_sets_total = 0;
    int64_t face_sets_examined = 0;
    int64_t orientation_ok = 0;
    int64_t position_ok = 0;
    int64_t concurrent_ok = 0;
    int64_t verification_rejected = 0;
    int64_t faces_excluded = 0;
    bool search_complete = false;
    std::string no_grasp_reason;
    double stage_time_s[5] = {0, 0, 0, 0, 0};
    double compute_time_s = 0;
    double mesh_time_s = 0;
    int64_t face_sets_evaluated = 0;
    int32_t symmetry_order = 0;
    std::vector<std::string> warnings;  // num_warnings of them
};

struct GraspResponseDecode {
    bool ok = false;               // the whole message decoded
    bool have_request_id = false;  // the fingerprint matched and request_id was read (also when !ok)
    std::string error;             // what is wrong and where, when !ok
};

// Bytes of one grasp_t on the wire (it has fixed-size fields only).
constexpr std::size_t kGraspWireBytes = 401;

// Decodes data[0, size) into *out. Never reads outside the buffer; allocates
// at most about twice size. When !ok, *out holds the fields read before the
// fault (request_id when have_request_id) and the rest at their defaults.
GraspResponseDecode decode_grasp_response(const void *data, std::size_t size, GraspResponse *out);

}  // namespace fcgmsg
