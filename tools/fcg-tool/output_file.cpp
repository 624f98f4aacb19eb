#include "output_file.h"

#include <cerrno>
#include <cstdio>
#include <cstring>

namespace fcg::tool {
namespace {

bool fail(const char *cmd, const std::string &path, int err, const std::string &tmp) {
    std::fprintf(stderr, "fcg-tool %s: cannot write %s: %s\n", cmd, path.c_str(), std::strerror(err ? err : EIO));
    if (!tmp.empty()) std::remove(tmp.c_str());
    return false;
}

}  // namespace

bool probe_output_file(const char *cmd, const std::string &path) {
    if (path.empty() || path == "-") {
        std::fprintf(stderr, "fcg-tool %s: --svg needs a file name ('-' is refused: stdout carries the report)\n",
                     cmd);
        return false;
    }
    const std::string tmp = path + ".tmp";
    std::FILE *f = std::fopen(tmp.c_str(), "wb");
    if (!f) return fail(cmd, path, errno, "");
    std::fclose(f);
    std::remove(tmp.c_str());
    return true;
}

bool write_output_file(const char *cmd, const std::string &path, const std::string &text) {
    const std::string tmp = path + ".tmp";
    std::FILE *f = std::fopen(tmp.c_str(), "wb");
    if (!f) return fail(cmd, path, errno, "");
    errno = 0;
    const bool written = std::fwrite(text.data(), 1, text.size(), f) == text.size() && std::fflush(f) == 0;
    const int write_err = errno ? errno : EIO;
    if (std::fclose(f) != 0 || !written) return fail(cmd, path, written ? errno : write_err, tmp);
    if (std::rename(tmp.c_str(), path.c_str()) != 0) return fail(cmd, path, errno, tmp);
    return true;
}

}  // namespace fcg::tool
