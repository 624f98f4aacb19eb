// The core reports failures by throwing fcg::Error; only the C API layer
// catches, turning it into a status code and message.
#pragma once

#include <stdexcept>
#include <string>

#include "fcg/status.h"

namespace fcg {

class Error : public std::runtime_error {
public:
    Error(fcg_status code, const std::string &message)
        : std::runtime_error(message), code_(code) {}
    fcg_status code() const noexcept { return code_; }

private:
    fcg_status code_;
};

[[noreturn]] void fail(fcg_status code, const std::string &message);

}  // namespace fcg
