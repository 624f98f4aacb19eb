#include "output_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <vector>

namespace fcg::tool {
namespace {

bool fail(const char *cmd, const std::string &path, int err) {
    std::fprintf(stderr, "fcg-tool %s: cannot write %s: %s\n", cmd, path.c_str(), std::strerror(err ? err : EIO));
    return false;
}

// A new, private temporary file next to `path` (so that rename() stays on
// one file system): mkstemp creates it exclusively, so it never follows a
// link, never clobbers a file of the user's and is never shared by two runs.
// Its mode becomes what a plain create would give (0666 & ~umask).
int make_temp(const std::string &path, std::string &tmp) {
    std::vector<char> name(path.begin(), path.end());
    name.push_back('.');
    name.insert(name.end(), 6, 'X');  // mkstemp replaces these six characters
    name.push_back('\0');
    const int fd = mkstemp(name.data());
    if (fd < 0) return -1;
    tmp.assign(name.data());
    const mode_t mask = umask(0);
    umask(mask);
    if (fchmod(fd, 0666 & ~mask) != 0) {
        const int err = errno;
        close(fd);
        unlink(tmp.c_str());
        errno = err;
        return -1;
    }
    return fd;
}

bool is_directory(const std::string &path) {
    struct stat st;
    return stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode);
}

}  // namespace

bool probe_output_file(const char *cmd, const std::string &path) {
    if (path.empty() || path == "-") {
        std::fprintf(stderr, "fcg-tool %s: --svg needs a file name ('-' is refused: stdout carries the report)\n",
                     cmd);
        return false;
    }
    if (path[0] == '-') {  // most likely the next option, taken as the file name
        std::fprintf(stderr, "fcg-tool %s: --svg needs a file name, got '%s' (write ./%s for such a file)\n", cmd,
                     path.c_str(), path.c_str());
        return false;
    }
    if (is_directory(path)) return fail(cmd, path, EISDIR);
    std::string tmp;
    const int fd = make_temp(path, tmp);
    if (fd < 0) return fail(cmd, path, errno);
    close(fd);
    unlink(tmp.c_str());
    return true;
}

bool write_output_file(const char *cmd, const std::string &path, const std::string &text) {
    std::string tmp;
    const int fd = make_temp(path, tmp);
    if (fd < 0) return fail(cmd, path, errno);
    int err = 0;
    for (size_t done = 0; done < text.size() && !err;) {
        const ssize_t n = write(fd, text.data() + done, text.size() - done);
        if (n > 0) done += static_cast<size_t>(n);
        else if (n < 0 && errno != EINTR) err = errno;
        else if (n == 0) err = EIO;
    }
    if (close(fd) != 0 && !err) err = errno;
    if (!err && rename(tmp.c_str(), path.c_str()) != 0) err = errno;
    if (err) {
        unlink(tmp.c_str());
        return fail(cmd, path, err);
    }
    return true;
}

}  // namespace fcg::tool
