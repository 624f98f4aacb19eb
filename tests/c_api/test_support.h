// Helpers for the C API tests: shapes into fcg_objects, temp files.
#pragma once

#include <fcg/fcg.h>

#include <functional>
#include <string>
#include <vector>

#include "shapes.h"

// EXPECT_CONTAINS(text, part): the message names what is wrong.
#define EXPECT_CONTAINS(text, part) \
    EXPECT_NE(std::string(text).find(part), std::string::npos) << "\"" << (text) << "\" lacks \"" << (part) << "\""

namespace fcg::test {

// An object from a mesh's arrays; nullptr (and the status) on failure.
fcg_object *from_mesh(const fcg::shapes::Mesh &m, fcg_status *status = nullptr,
                      const fcg_load_options *opts = nullptr);

// A fresh temporary directory for one test, removed by the destructor.
class TempDir {
public:
    TempDir();
    ~TempDir();
    std::string path(const std::string &name) const { return dir_ + "/" + name; }
    std::string write(const std::string &name, const std::string &content) const;

private:
    std::string dir_;
};

// While it lives, the C and the C++ global locale are one with a decimal
// comma (de_DE.UTF-8, or another such as tr_TR.UTF-8 from its source
// tr_TR): the installed one, or else one that localedef builds into a
// temporary folder (found through LOCPATH). error() says why there is none
// ("" when there is): a test fails then, it does not skip. LANGUAGE is unset
// meanwhile, so that messages follow the locale. The destructor sets both
// back to "C".
class CommaLocale {
public:
    explicit CommaLocale(const char *name = "de_DE.UTF-8", const char *source = "de_DE");
    ~CommaLocale();
    const std::string &error() const { return error_; }

private:
    TempDir dir_;
    std::string error_;
    bool set_locpath_ = false;
    std::string saved_language_;  // LANGUAGE, unset while it lives
    bool had_language_ = false;
};

// Runs fn in a forked child that may start at most `extra_threads` more
// threads, and returns what fn returned there. RLIMIT_NPROC counts the tasks
// of the real user and binds root only once it is another user, so as root
// the child first becomes an unused uid; as another user, whose other
// processes count too, it may start none. cap.started says how many threads
// could start in the child (probed before fn); cap.failure why the cap could
// not be set or the child did not exit normally ("" when all went well).
struct ThreadCap {
    int started = -1;
    std::string failure;
};
std::string in_child_with_few_threads(unsigned extra_threads, ThreadCap &cap, const std::function<std::string()> &fn);

// Every grasp of a plan result, each struct zeroed before it is filled.
std::vector<fcg_grasp> grasps_of(const fcg_plan_result *r);
// The same grasps, byte for byte.
void expect_same_grasps(const std::vector<fcg_grasp> &got, const std::vector<fcg_grasp> &want);

// The object's load warnings, in order.
std::vector<std::string> warnings_of(const fcg_object *obj);

struct FaceData {
    double normal[3];
    double area;
    std::vector<std::vector<double>> loops;
    std::vector<std::vector<double>> pieces;
};
FaceData face_data(const fcg_object *obj, size_t face);

}  // namespace fcg::test
