// InlineVector<T, N>: a short list of plain values (indices), stored inline
// up to N entries and on the heap beyond. The search clips hundreds of
// thousands of small polytopes, nearly all of whose faces have few vertices
// (geometry::IndexLoop), and a scan's faces are nearly all one triangle
// (polyhedron::TriangleRegion): with a std::vector each, allocation was a
// tenth of the search, and the scattered lists a tenth of building a scan.
// T must be copyable and comparable bytewise (an integer type).
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <initializer_list>
#include <type_traits>
#include <vector>

namespace fcg {

template <class T, uint32_t N>
class InlineVector {
    static_assert(std::is_trivially_copyable_v<T>, "copied with memcpy");
    static_assert(std::has_unique_object_representations_v<T>, "compared with memcmp");
    static_assert(N > 0, "room for one inline");

public:
    static constexpr uint32_t kInline = N;

    InlineVector() = default;
    InlineVector(std::initializer_list<T> v) { append(v.begin(), v.size()); }
    explicit InlineVector(const std::vector<T> &v) { append(v.data(), v.size()); }
    InlineVector(const InlineVector &o) { append(o.data(), o.size_); }
    InlineVector(InlineVector &&o) noexcept { take(o); }
    InlineVector &operator=(const InlineVector &o) {
        if (this != &o) {
            size_ = 0;
            append(o.data(), o.size_);
        }
        return *this;
    }
    InlineVector &operator=(InlineVector &&o) noexcept {
        if (this != &o) {
            release();
            take(o);
        }
        return *this;
    }
    ~InlineVector() { release(); }

    size_t size() const { return size_; }
    bool empty() const { return size_ == 0; }
    T *data() { return heap_ ? heap_ : inline_; }
    const T *data() const { return heap_ ? heap_ : inline_; }
    T &operator[](size_t i) { return data()[i]; }
    T operator[](size_t i) const { return data()[i]; }
    T *begin() { return data(); }
    T *end() { return data() + size_; }
    const T *begin() const { return data(); }
    const T *end() const { return data() + size_; }
    T front() const { return data()[0]; }
    T back() const { return data()[size_ - 1]; }

    void reserve(size_t n) {
        if (n > cap_) grow(n);
    }
    void push_back(T v) {
        if (size_ == cap_) grow(2 * size_t{cap_});
        data()[size_++] = v;
    }
    void pop_back() { --size_; }
    void clear() { size_ = 0; }
    // Shrinks, or grows with zeros.
    void resize(size_t n) {
        reserve(n);
        for (size_t i = size_; i < n; ++i) data()[i] = T{};
        size_ = static_cast<uint32_t>(n);
    }

    friend bool operator==(const InlineVector &a, const InlineVector &b) {
        return a.size_ == b.size_ && std::memcmp(a.data(), b.data(), a.size_ * sizeof(T)) == 0;
    }
    friend bool operator!=(const InlineVector &a, const InlineVector &b) { return !(a == b); }

private:
    void append(const T *v, size_t n) {
        reserve(size_ + n);
        if (n) std::memcpy(data() + size_, v, n * sizeof(T));
        size_ += static_cast<uint32_t>(n);
    }
    void grow(size_t n) {
        n = std::max(n, size_t{size_} + 1);  // (always so; said for the compiler's overflow check)
        T *p = new T[n];
        if (size_) std::memcpy(p, data(), size_ * sizeof(T));
        delete[] heap_;
        heap_ = p;
        cap_ = static_cast<uint32_t>(n);
    }
    void release() {
        delete[] heap_;
        heap_ = nullptr;
        cap_ = kInline;
        size_ = 0;
    }
    // Leaves o empty (and inline).
    void take(InlineVector &o) {
        size_ = o.size_;
        if (o.heap_) {
            heap_ = o.heap_;
            cap_ = o.cap_;
            o.heap_ = nullptr;
            o.cap_ = kInline;
        } else if (size_) {
            std::memcpy(inline_, o.inline_, size_ * sizeof(T));
        }
        o.size_ = 0;
    }

    T inline_[kInline];
    T *heap_ = nullptr;
    uint32_t size_ = 0, cap_ = kInline;
};

}  // namespace fcg
