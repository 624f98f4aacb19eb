// fcg-tool: the command line of libfcg.
#include <cerrno>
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
              "Exit codes: 0 success, 2 bad usage, bad input or stdout not written (the message is on stderr),\n"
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

// Every command prints to stdout through stdio: a write that failed (a full
// disk, a closed stdout) is found here, once, and is exit 2 whatever the
// command returned (3, no grasp, included: the report was not delivered).
// `earlier` is errno as the command left it: glibc drops the buffer of a
// write that failed, so when that was before this flush its reason is only
// there (printing is each command's last step but freeing and closing).
int check_stdout(int code, int earlier) {
    errno = 0;
    const int err = std::fflush(stdout) == 0 ? 0 : errno;
    if (err == 0 && !std::ferror(stdout)) return code;
    const int why = err ? err : earlier;
    if (why) std::fprintf(stderr, "fcg-tool: cannot write standard output: %s\n", std::strerror(why));
    else std::fprintf(stderr, "fcg-tool: cannot write standard output\n");
    return fcg::tool::kExitBadInput;
}

}  // namespace

int main(int argc, char **argv) {
    int code;
    // Out of memory anywhere (a huge input, say) is bad input, not an abort.
    try {
        code = run(std::vector<std::string>(argv + 1, argv + argc));
    } catch (const std::bad_alloc &) {
        std::fprintf(stderr, "fcg-tool: out of memory\n");
        code = fcg::tool::kExitBadInput;
    }
    return check_stdout(code, errno);
}
