// fcg-tool's subcommands. Each takes the arguments after its name and returns
// the process exit code: 0 success, 2 bad usage or bad input.
#pragma once

#include <string>
#include <vector>

namespace fcg::tool {

constexpr int kExitOk = 0;
constexpr int kExitBadInput = 2;

int faces_command(const std::vector<std::string> &args);
void faces_usage();

}  // namespace fcg::tool
