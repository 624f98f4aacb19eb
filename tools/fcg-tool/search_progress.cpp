#include "search_progress.h"

#include <algorithm>
#include <atomic>
#include <csignal>
#include <cstdio>
#include <string>

#include <unistd.h>

#include "number_text.h"

namespace fcg::tool {

namespace {

// Set by the SIGINT handler, read by the progress callback on the library's
// threads: a lock-free atomic, so both are safe.
std::atomic<int> g_interrupted{0};
static_assert(std::atomic<int>::is_always_lock_free, "the signal handler needs a lock-free flag");
struct sigaction g_previous;
bool g_installed = false;

extern "C" void on_sigint(int) { g_interrupted.store(1); }

// A duration for people: 0.4 s, 12 s, 3.5 min, 2.1 h, 4.0 days.
std::string duration_text(double s) {
    if (s < 10) return fixed_text(s, 1) + " s";
    if (s < 120) return fixed_text(s, 0) + " s";
    if (s < 7200) return fixed_text(s / 60, 1) + " min";
    if (s < 172800) return fixed_text(s / 3600, 1) + " h";
    return fixed_text(s / 86400, 1) + " days";
}

// Expected to take longer than this: say how to stop it.
constexpr double kLongSearchS = 10;

}  // namespace

SearchWatch::SearchWatch(const char *cmd, bool show, double interval_s, uint64_t max_face_sets, double time_budget_s)
    : cmd_(cmd),
      show_(show),
      tty_(isatty(STDERR_FILENO) == 1),
      interval_s_(interval_s),
      cap_(max_face_sets),
      budget_s_(time_budget_s) {
    g_interrupted.store(0);
    // A SIGINT ignored on entry (a background job of a script) stays ignored.
    g_installed = sigaction(SIGINT, nullptr, &g_previous) == 0 && g_previous.sa_handler != SIG_IGN;
    if (!g_installed) return;
    struct sigaction sa = {};
    sa.sa_handler = on_sigint;
    sigemptyset(&sa.sa_mask);
    // The second Ctrl-C gets the default action; the progress reports'
    // writes are restarted rather than failing with EINTR.
    sa.sa_flags = SA_RESETHAND | SA_RESTART;
    sigaction(SIGINT, &sa, nullptr);
}

SearchWatch::~SearchWatch() {
    if (g_installed) sigaction(SIGINT, &g_previous, nullptr);
    g_installed = false;
}

void SearchWatch::attach(fcg_plan_options &o) {
    o.progress = &SearchWatch::report;
    o.progress_payload = this;
    o.progress_interval_s = interval_s_;
}

bool SearchWatch::interrupted() const { return g_interrupted.load() != 0; }

int SearchWatch::report(uint64_t examined, uint64_t total, uint64_t valid, double elapsed_s, void *self) {
    auto *w = static_cast<SearchWatch *>(self);
    if (g_interrupted.load()) return 1;
    // Time left at the pace so far, to the cap or the end, within the budget.
    const uint64_t end = w->cap_ > 0 && w->cap_ < total ? w->cap_ : total;
    double left = examined > 0 && examined <= end
                      ? elapsed_s * static_cast<double>(end - examined) / static_cast<double>(examined)
                      : -1;
    if (left >= 0 && w->budget_s_ > 0 && left > w->budget_s_ - elapsed_s) left = std::max(0.0, w->budget_s_ - elapsed_s);
    const std::string eta = left >= 0 ? ", about " + duration_text(left) + " left" : "";
    if (!w->hinted_ && w->cap_ == 0 && w->budget_s_ == 0 && left > kLongSearchS) {
        w->hinted_ = true;
        const char *how = g_installed ? "Ctrl-C stops the search and prints the best grasps found so far (or use "
                                        "--time-budget S, --max-face-sets N)"
                                      : "--time-budget S or --max-face-sets N stop it early";
        std::fprintf(stderr, "%sfcg-tool %s: %llu face sets to examine%s at this pace; %s\n",
                     w->line_open_ ? "\r\033[K" : "", w->cmd_, static_cast<unsigned long long>(total), eta.c_str(),
                     how);
        w->line_open_ = false;
    }
    if (w->show_) {
        // Counted against the cap when there is one, as the time left is.
        const double pct = end ? 100.0 * static_cast<double>(examined) / static_cast<double>(end) : 100.0;
        const std::string capped =
            end < total ? ", capped (" + std::to_string(static_cast<unsigned long long>(total)) + " in all)" : "";
        std::fprintf(stderr, "%sfcg-tool %s: %llu of %llu face sets (%s%%)%s, %llu valid, %s%s%s",
                     w->tty_ ? "\r\033[K" : "", w->cmd_, static_cast<unsigned long long>(examined),
                     static_cast<unsigned long long>(end), fixed_text(pct, 1).c_str(), capped.c_str(),
                     static_cast<unsigned long long>(valid),
                     duration_text(elapsed_s).c_str(), eta.c_str(), w->tty_ ? "" : "\n");
        w->line_open_ = w->tty_;
    }
    std::fflush(stderr);
    return 0;
}

void SearchWatch::finish(const fcg_plan_stats &stats) {
    if (line_open_) std::fputs("\r\033[K", stderr);
    line_open_ = false;
    if (interrupted() && !stats.complete)
        std::fprintf(stderr,
                     "fcg-tool %s: interrupted after %llu of %llu face sets; the grasps rank only the sets "
                     "examined\n",
                     cmd_, static_cast<unsigned long long>(stats.face_sets_examined),
                     static_cast<unsigned long long>(stats.face_sets_total));
    else if (interrupted())  // after the last set (or before the first report): nothing was cut short
        std::fprintf(stderr, "fcg-tool %s: Ctrl-C came when every face set had been examined: the results are "
                     "complete\n", cmd_);
    std::fflush(stderr);
}

}  // namespace fcg::tool
