#include "output_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "utf8.h"

namespace fcg::tool {
namespace {

bool fail(const char *cmd, const std::string &path, int err) {
    std::fprintf(stderr, "fcg-tool %s: cannot write %s: %s\n", cmd, terminal_text(path).c_str(), std::strerror(err ? err : EIO));
    return false;
}

// A new, private temporary file next to `path` (so that rename() stays on
// one file system): mkstemp creates it exclusively, so it never follows a
// link, never clobbers a file of the user's and is never shared by two runs.
// Its mode becomes `mode`: the replaced file's, or what a plain create
// would give (0666 & ~umask).
int make_temp(const std::string &path, mode_t mode, std::string &tmp) {
    std::vector<char> name(path.begin(), path.end());
    name.push_back('.');
    name.insert(name.end(), 6, 'X');  // mkstemp replaces these six characters
    name.push_back('\0');
    const int fd = mkstemp(name.data());
    if (fd < 0) return -1;
    tmp.assign(name.data());
    if (fchmod(fd, mode) != 0) {
        const int err = errno;
        close(fd);
        unlink(tmp.c_str());
        errno = err;
        return -1;
    }
    return fd;
}

// What PATH names, resolved for writing by replacement: a symbolic link is
// followed to its file (the link stays, the file is replaced; not another
// user's link in a shared directory, as the kernel would not); an existing
// regular file keeps its mode; anything else that exists (a directory, a
// device such as /dev/null, a FIFO, a socket) is refused, since renaming
// over it would remove it. False with a message on stderr.
bool resolve_target(const char *cmd, const std::string &path, std::string &target, mode_t &mode) {
    target = path;
    const mode_t mask = umask(0);
    umask(mask);
    mode = 0666 & ~mask;
    struct stat st;
    if (lstat(path.c_str(), &st) != 0) {
        if (errno == ENOENT) return true;  // a new file
        return fail(cmd, path, errno);
    }
    if (S_ISLNK(st.st_mode)) {
        // Followed here, not by the kernel, so its rule for links in sticky
        // world-writable directories (fs.protected_symlinks) is applied here
        // too: there a link is followed only if it is the caller's or the
        // directory owner's, or another user's link in /tmp could send
        // root's picture over any file.
        const size_t slash = path.find_last_of('/');
        const std::string dir = slash == std::string::npos ? "." : slash == 0 ? "/" : path.substr(0, slash);
        struct stat ds;
        if (stat(dir.c_str(), &ds) != 0) return fail(cmd, path, errno);
        const bool shared = (ds.st_mode & S_ISVTX) && (ds.st_mode & S_IWOTH);
        if (shared && st.st_uid != geteuid() && st.st_uid != ds.st_uid) {
            std::fprintf(stderr,
                         "fcg-tool %s: cannot write %s: it is a symbolic link of another user in a shared "
                         "directory (sticky and world-writable, as /tmp), which is not followed\n",
                         cmd, terminal_text(path).c_str());
            return false;
        }
        char *real = realpath(path.c_str(), nullptr);
        if (!real) {
            std::fprintf(stderr, "fcg-tool %s: cannot write %s: it is a symbolic link to nothing that exists (%s)\n",
                         cmd, terminal_text(path).c_str(), std::strerror(errno));
            return false;
        }
        target = real;
        std::free(real);
        if (stat(target.c_str(), &st) != 0) return fail(cmd, path, errno);
    }
    if (S_ISDIR(st.st_mode)) return fail(cmd, path, EISDIR);
    if (!S_ISREG(st.st_mode)) {
        std::fprintf(stderr,
                     "fcg-tool %s: cannot write %s: it is not a regular file (a device, FIFO or socket), and the "
                     "picture replaces the file it is written to; give the name of a file\n",
                     cmd, terminal_text(path).c_str());
        return false;
    }
    mode = st.st_mode & 07777;
    return true;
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
                     terminal_text(path).c_str(), terminal_text(path).c_str());
        return false;
    }
    std::string target, tmp;
    mode_t mode = 0;
    if (!resolve_target(cmd, path, target, mode)) return false;
    const int fd = make_temp(target, mode, tmp);
    if (fd < 0) return fail(cmd, path, errno);
    close(fd);
    unlink(tmp.c_str());
    return true;
}

bool write_output_file(const char *cmd, const std::string &path, const std::string &text) {
    std::string target, tmp;
    mode_t mode = 0;
    if (!resolve_target(cmd, path, target, mode)) return false;
    const int fd = make_temp(target, mode, tmp);
    if (fd < 0) return fail(cmd, path, errno);
    int err = 0;
    for (size_t done = 0; done < text.size() && !err;) {
        const ssize_t n = write(fd, text.data() + done, text.size() - done);
        if (n > 0) done += static_cast<size_t>(n);
        else if (n < 0 && errno != EINTR) err = errno;
        else if (n == 0) err = EIO;
    }
    if (close(fd) != 0 && !err) err = errno;
    if (!err && rename(tmp.c_str(), target.c_str()) != 0) err = errno;
    if (err) {
        unlink(tmp.c_str());
        return fail(cmd, path, err);
    }
    return true;
}

}  // namespace fcg::tool
