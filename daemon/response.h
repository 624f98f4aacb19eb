// A grasp_response_t under construction (the generated struct plus the
// storage its pointers refer to), and its encoding.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "fcgmsg_grasp_response_t.h"

namespace fcgd {

struct Response {
    fcgmsg_grasp_response_t msg{};  // strings and grasps are set by encode()
    std::string client_id, daemon_id, status_message, no_grasp_reason;
    std::vector<fcgmsg_grasp_t> grasps;
    std::vector<std::string> warnings;

    // An answer without grasps: an error, busy, shutting down.
    static Response error(int64_t request_id, const std::string &client_id, const std::string &daemon_id,
                          int32_t status, const std::string &message);
    // The wire bytes; utime is the time of the call.
    std::vector<uint8_t> encode();

private:
    std::vector<char *> warning_ptrs_;  // what msg.warnings points at, set by encode()
};

int64_t now_utime();

}  // namespace fcgd
