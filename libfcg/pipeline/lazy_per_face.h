// A value per face computed the first time it is asked for: a search capped
// at a few sets on a scan of 20,000 faces reads a handful of them.
#pragma once

#include <cstddef>
#include <functional>
#include <memory>
#include <mutex>
#include <vector>

namespace fcg::pipeline::detail {

template <class T>
class LazyPerFace {
public:
    // make(i) is the value of face i; it must outlive this, and give the
    // same value whichever thread calls it.
    LazyPerFace(size_t n, std::function<T(size_t)> make)
        : make_(std::move(make)), values_(n), once_(new std::once_flag[n]) {}
    // Safe to call from several threads.
    const T &operator[](size_t i) const {
        std::call_once(once_[i], [this, i] { values_[i] = make_(i); });
        return values_[i];
    }

private:
    std::function<T(size_t)> make_;
    mutable std::vector<T> values_;
    std::unique_ptr<std::once_flag[]> once_;
};

}  // namespace fcg::pipeline::detail
