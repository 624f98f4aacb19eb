#include "response.h"

#include <chrono>

namespace fcgd {

int64_t now_utime() {
    return std::chrono::duration_cast<std::chrono::microseconds>(
               std::chrono::system_clock::now().time_since_epoch())
        .count();
}

Response Response::error(int64_t request_id, const std::string &client_id, const std::string &daemon_id,
                         int32_t status, const std::string &message) {
    Response r;
    r.msg.request_id = request_id;
    r.msg.status = status;
    r.client_id = client_id;
    r.daemon_id = daemon_id;
    r.status_message = message;
    return r;
}

std::vector<uint8_t> Response::encode() {
    msg.utime = now_utime();
    msg.client_id = const_cast<char *>(client_id.c_str());
    msg.daemon_id = const_cast<char *>(daemon_id.c_str());
    msg.status_message = const_cast<char *>(status_message.c_str());
    msg.no_grasp_reason = const_cast<char *>(no_grasp_reason.c_str());
    msg.num_grasps = static_cast<int32_t>(grasps.size());
    msg.grasps = grasps.data();
    warning_ptrs_.clear();
    for (std::string &w : warnings) warning_ptrs_.push_back(const_cast<char *>(w.c_str()));
    msg.num_warnings = static_cast<int32_t>(warnings.size());
    msg.warnings = warning_ptrs_.data();
    std::vector<uint8_t> out(static_cast<std::size_t>(fcgmsg_grasp_response_t_encoded_size(&msg)));
    const int n = fcgmsg_grasp_response_t_encode(out.data(), 0, static_cast<int>(out.size()), &msg);
    out.resize(n < 0 ? 0 : static_cast<std::size_t>(n));
    return out;
}

}  // namespace fcgd
