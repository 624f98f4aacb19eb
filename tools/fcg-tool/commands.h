// fcg-tool's subcommands. Each takes the arguments after its name and returns
// the process exit code: 0 success, 2 bad usage or bad input, 3 no grasp,
// 4 no answer (request).
#pragma once

#include <string>
#include <vector>

namespace fcg::tool {

constexpr int kExitOk = 0;
constexpr int kExitBadInput = 2;
constexpr int kExitNoGrasp = 3;  // not an error: the search found no force-closure grasp
constexpr int kExitNoAnswer = 4; // request: fcgd did not answer in time

int faces_command(const std::vector<std::string> &args);
void faces_usage();
int grasp_command(const std::vector<std::string> &args);
void grasp_usage();
int check_command(const std::vector<std::string> &args);
void check_usage();
int request_command(const std::vector<std::string> &args);
void request_usage();

}  // namespace fcg::tool
