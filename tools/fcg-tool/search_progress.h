// fcg-tool grasp's side of a running search: progress on stderr, and Ctrl-C
// stopping the search early so that the best grasps found so far are still
// printed (a second Ctrl-C kills the process as usual).
#pragma once

#include <cstdint>

#include <fcg/fcg.h>

namespace fcg::tool {

class SearchWatch {
public:
    // show: a progress report about every interval_s (one line overwritten in
    // place when stderr is a terminal, else one line per report). Whatever
    // `show`, a search with neither a face-set cap nor a time budget that is
    // expected to take long says once how to stop it. max_face_sets and
    // time_budget_s (0: none) are the plan's, for the time left.
    SearchWatch(const char *cmd, bool show, double interval_s, uint64_t max_face_sets, double time_budget_s);
    ~SearchWatch();  // puts the previous SIGINT action back
    SearchWatch(const SearchWatch &) = delete;
    SearchWatch &operator=(const SearchWatch &) = delete;

    void attach(fcg_plan_options &o);
    // After the plan: clears the progress line and, when Ctrl-C stopped the
    // search, says so (with the counts of the search's stats).
    void finish(const fcg_plan_stats &stats);
    bool interrupted() const;

private:
    static int report(uint64_t examined, uint64_t total, uint64_t valid, double elapsed_s, void *self);
    const char *cmd_;
    bool show_, tty_, hinted_ = false, line_open_ = false;
    double interval_s_;
    uint64_t cap_;
    double budget_s_;
};

}  // namespace fcg::tool
