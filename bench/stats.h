// Small statistics shared by the benchmark programs.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

namespace fcg::bench {

// The median; NaN for no values.
inline double median(std::vector<double> v) {
    if (v.empty()) return NAN;
    std::sort(v.begin(), v.end());
    const size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace fcg::bench
