// A value per face computed the first time it is asked for: a search capped
// at a few sets on a scan of 20,000 faces reads a handful of them.
#pragma once

#include <cstddef>
#include <functional>
#include <memory>
#include <mutex>

namespace fcg::pipeline::detail {

template <class T>
class LazyPerFace {
public:
    // make(i) is the value of face i, the same whichever thread calls it;
    // what it refers to must outlive this.
    LazyPerFace(size_t n, std::function<T(size_t)> make)
        : make_(std::move(make)), values_(std::make_unique<T[]>(n)), once_(std::make_unique<std::once_flag[]>(n)) {}
    // Safe to call from several threads.
    const T &operator[](size_t i) const {
        std::call_once(once_[i], [this, i] { values_[i] = make_(i); });
        return values_[i];
    }

private:
    std::function<T(size_t)> make_;
    std::unique_ptr<T[]> values_;  // (not a vector: vector<bool> shares words between faces)
    std::unique_ptr<std::once_flag[]> once_;
};

}  // namespace fcg::pipeline::detail
