// fcg-tool: the command line of libfcg.
#include <cstdio>
#include <cstring>
#include <new>
#include <string>
#include <vector>

#include <fcg/fcg.h>

#include "commands.h"

namespace {

void usage() {
    std::puts("usage: fcg-tool COMMAND [ARGS]\n"
              "\n"
              "commands:\n"
              "  faces [MESH] [--json] [--svg FILE]   what libfcg makes of a mesh: faces, volume, centre of mass\n"
              "  grasp [MESH] [--mu M] [--json] [--svg FILE] ...   plan four-finger force-closure grasps\n"
              "  check [MESH] CONTACTS.json [--mu M] [--json]   score given contacts in wrench space\n"
              "  request [MESH] [--mu M] [--lcm-url URL] [--json] ...   ask a running fcgd (LCM) for grasps\n"
              "\n"
              "  fcg-tool COMMAND --help   help on one command\n"
              "  fcg-tool --version        the version of fcg-tool and of the libfcg it runs on\n"
              "\n"
              "With no MESH a command uses the built-in example (a rhombicuboctahedron, 26 faces).\n"
              "Exit codes: 0 success, 2 bad usage or bad input (the message is on stderr),\n"
              "3 no force-closure grasp found (grasp, request) or a set is not force closure (check),\n"
              "4 no answer from fcgd in time (request).");
}

int run(const std::vector<std::string> &argv) {
    std::vector<std::string> args(argv);
    if (args.empty() || args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
        usage();
        return args.empty() ? fcg::tool::kExitBadInput : fcg::tool::kExitOk;
    }
    if (args[0] == "--version") {
        std::printf("fcg-tool %s (libfcg %s, ABI %d)\n", FCG_VERSION_STRING, fcg_version_string(), fcg_abi_version());
        return fcg::tool::kExitOk;
    }
    const std::string cmd = args[0];
    args.erase(args.begin());
    if (cmd == "faces") return fcg::tool::faces_command(args);
    if (cmd == "grasp") return fcg::tool::grasp_command(args);
    if (cmd == "check") return fcg::tool::check_command(args);
    if (cmd == "request") return fcg::tool::request_command(args);
    std::fprintf(stderr, "fcg-tool: unknown command '%s' (see fcg-tool --help)\n", cmd.c_str());
    return fcg::tool::kExitBadInput;
}

}  // namespace

int main(int argc, char **argv) {
    // Out of memory anywhere (a huge input, say) is bad input, not an abort.
    try {
        return run(std::vector<std::string>(argv + 1, argv + argc));
    } catch (const std::bad_alloc &) {
        std::fprintf(stderr, "fcg-tool: out of memory\n");
        return fcg::tool::kExitBadInput;
    }
}
