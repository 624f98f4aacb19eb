#include "verify/hull_margin.h"

#include <Eigen/SVD>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <vector>

extern "C" {
#include <libqhull_r/libqhull_r.h>
}

#include "common/c_locale.h"

namespace fcg::verify {
namespace {

// Owns one qhull run: qh_zero before, qh_freeqhull + qh_memfreeshort after,
// whatever happened in between. qhull's own error handling (setjmp/longjmp)
// stays inside qh_new_qhull, which returns an exit code; nothing here calls
// qhull functions that could longjmp or exit() after that.
class QhullRun {
public:
    QhullRun() {
        // Qhull writes error reports and help text to its error stream; a
        // fixed in-memory buffer keeps stdout/stderr clean and needs no file
        // system. Writes past the end are dropped by fmemopen.
        err_ = fmemopen(errbuf_, sizeof errbuf_ - 1, "w");
        qh_zero(&qh_, err_);
    }
    ~QhullRun() {
        qh_freeqhull(&qh_, !qh_ALL);
        int curlong = 0, totlong = 0;
        qh_memfreeshort(&qh_, &curlong, &totlong);
        if (err_) std::fclose(err_);
    }
    QhullRun(const QhullRun &) = delete;
    QhullRun &operator=(const QhullRun &) = delete;

    bool stream_ok() const { return err_ != nullptr; }

    // `merge` false: "Q0", no facet merging, about 3x faster in 6-D; qhull
    // then stops with a precision error (never a wrong hull) on input it
    // cannot handle without merging, and the caller runs again with merging.
    // "Qx" (exact pre-merges) is qhull's default from 5-D up anyway; naming
    // it keeps the behaviour the same in every dimension. No joggle (QJ): it
    // would move the facets and so the margin. No output file: we read the
    // facet list directly.
    int run(int dim, int count, double *coords, bool merge) {
        const ScopedCLocale c_numbers;  // qhull prints its messages' numbers with fprintf
        char merged[] = "qhull Qx", unmerged[] = "qhull Q0";
        return qh_new_qhull(&qh_, dim, count, coords, False, merge ? merged : unmerged, nullptr, err_);
    }

    qhT *qh() { return &qh_; }

    std::string first_error_line() {
        if (!err_) return "";
        std::fflush(err_);
        std::string s(errbuf_);
        const auto eol = s.find('\n');
        return eol == std::string::npos ? s : s.substr(0, eol);
    }

private:
    qhT qh_;
    char errbuf_[4096] = {};
    FILE *err_ = nullptr;
};

double smallest_centred_singular_value(const Eigen::MatrixXd &points) {
    const Eigen::MatrixXd centred = points.colwise() - points.rowwise().mean();
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(centred);
    const auto &s = svd.singularValues();  // min(d, n) values, descending
    return s.size() < points.rows() ? 0.0 : s(points.rows() - 1);
}

}  // namespace

HullMargin origin_margin(const Eigen::MatrixXd &points, double flat_tolerance) {
    HullMargin out;
    const int dim = static_cast<int>(points.rows());
    const int count = static_cast<int>(points.cols());
    if (count < dim + 1) {
        out.detail = "fewer than " + std::to_string(dim + 1) + " points";
        return out;
    }
    if (flat_tolerance >= 0.0 && smallest_centred_singular_value(points) <= flat_tolerance) {
        out.detail = "points lie on a hyperplane (within tolerance)";
        return out;
    }

    // Column-major d x n is exactly qhull's layout (point after point). qhull
    // may scale or rotate in place with some options, so give it a copy.
    std::vector<double> coords(points.data(), points.data() + points.size());
    auto run = std::make_unique<QhullRun>();  // qhT is a few kB: keep it off the stack
    if (!run->stream_ok()) {
        out.status = HullMargin::Status::failed;
        out.detail = "could not open qhull's error stream";
        return out;
    }
    int code = run->run(dim, count, coords.data(), false);
    if (code != qh_ERRnone) {
        // Precision trouble without merging (or singular input): start over
        // with merging, which also gives the definitive error codes below.
        coords.assign(points.data(), points.data() + points.size());
        run = std::make_unique<QhullRun>();
        if (!run->stream_ok()) {
            out.status = HullMargin::Status::failed;
            out.detail = "could not open qhull's error stream";
            return out;
        }
        code = run->run(dim, count, coords.data(), true);
        out.merged = true;
    }
    if (code == qh_ERRsingular || code == qh_ERRinput) {
        // Flat to qhull's precision though not to ours.
        out.status = HullMargin::Status::flat;
        out.detail = run->first_error_line();
        return out;
    }
    if (code != qh_ERRnone) {
        out.status = HullMargin::Status::failed;
        out.detail = "qhull exit code " + std::to_string(code) + ": " + run->first_error_line();
        return out;
    }

    qhT *qh = run->qh();
    double margin = std::numeric_limits<double>::infinity();
    int facets = 0;
    facetT *facet;
    FORALLfacets {
        // qhull's facet normals are unit; dividing by the norm again costs
        // nothing and does not rely on it.
        const Eigen::Map<const Eigen::VectorXd> n(facet->normal, dim);
        margin = std::min(margin, -facet->offset / n.norm());
        ++facets;
    }
    out.status = HullMargin::Status::ok;
    out.margin = margin;
    out.facets = facets;
    return out;
}

}  // namespace fcg::verify
