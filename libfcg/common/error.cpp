#include "common/error.h"

namespace fcg {

void fail(fcg_status code, const std::string &message) { throw Error(code, message); }

}  // namespace fcg
