// A grasp request as fcgd works with it, and its safe decoding from the raw
// bytes of an fcgmsg.grasp_request_t. lcm-gen 1.3.1's generated C decoder
// trusts array lengths and string terminators (it allocates before checking
// the buffer, leaks on truncation, and can read past it), so fcgd walks the
// message itself with every length checked.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace fcgd {

struct Request {
    int64_t request_id = 0;
    int64_t utime = 0;
    std::string client_id;
    std::string reply_channel;
    std::string mesh_path;
    std::vector<double> vertices;    // 3 per vertex
    std::vector<int32_t> triangles;  // 3 per triangle
    double mu = 0;
    int32_t max_grasps = 0;
    int32_t grasp_types = 0;
    double edge_margin = -1;
    bool has_center_of_mass = false;
    double center_of_mass[3] = {0, 0, 0};
    double time_budget_s = 0;
    int64_t max_face_sets = 0;
};

struct DecodeResult {
    enum Kind {
        kOk,             // *request is complete
        kMalformed,      // the fingerprint matched but the body is bad; the prefix
                         // fields that could be read (request_id at least) are set
        kUndecodable,    // not a grasp_request_t at all (or too short for its id)
    } kind = kUndecodable;
    bool have_client_id = false;
    bool have_reply_channel = false;
    std::string error;  // what is wrong, for kMalformed and kUndecodable
};

// Decodes data[0, size) into *out. Never reads outside the buffer, never
// allocates more than a small multiple of size.
DecodeResult decode_request(const void *data, std::size_t size, Request *out);

}  // namespace fcgd
