#include "mesh/large_stack.h"

#include <pthread.h>

#include <exception>
#include <new>

#include "common/c_locale.h"

namespace fcg::mesh {
namespace {

// Runs fn with this thread in the "C" locale, then gives the thread its
// locale back. assimp's AMF and X3D importers read numbers with strtod,
// which follows LC_NUMERIC: under a host program's setlocale(LC_ALL, "") to
// a decimal comma they read "0.5" as 0. A new thread starts in the global
// locale, whatever the calling thread's uselocale() was.
void in_c_locale(const std::function<void()> &fn) {
    if (!c_locale()) throw std::bad_alloc();  // newlocale's only failure: ENOMEM
    const ScopedCLocale c;
    fn();
}

struct Job {
    const std::function<void()> *fn;
    std::exception_ptr error;
};

void *trampoline(void *arg) {
    auto *job = static_cast<Job *>(arg);
    try {
        in_c_locale(*job->fn);
    } catch (...) {
        job->error = std::current_exception();
    }
    return nullptr;
}

}  // namespace

void run_with_large_stack(const std::function<void()> &fn, std::size_t stack_bytes) {
    Job job{&fn, nullptr};
    pthread_attr_t attr;
    bool started = false;
    pthread_t thread;
    if (pthread_attr_init(&attr) == 0) {
        if (pthread_attr_setstacksize(&attr, stack_bytes) == 0)
            started = pthread_create(&thread, &attr, trampoline, &job) == 0;
        pthread_attr_destroy(&attr);
    }
    if (!started) {
        in_c_locale(fn);
        return;
    }
    pthread_join(thread, nullptr);
    if (job.error) std::rethrow_exception(job.error);
}

}  // namespace fcg::mesh
