// IndexLoop: a face's vertex indices, stored inline up to kInline entries.
// The search clips hundreds of thousands of small polytopes, nearly all of
// whose faces have few vertices; with a std::vector per face, allocation
// was a tenth of the search. Longer loops move to the heap.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <initializer_list>
#include <vector>

namespace fcg::geometry {

class IndexLoop {
public:
    static constexpr uint32_t kInline = 12;

    IndexLoop() = default;
    IndexLoop(std::initializer_list<int> v) { append(v.begin(), v.size()); }
    explicit IndexLoop(const std::vector<int> &v) { append(v.data(), v.size()); }
    IndexLoop(const IndexLoop &o) { append(o.data(), o.size_); }
    IndexLoop(IndexLoop &&o) noexcept { take(o); }
    IndexLoop &operator=(const IndexLoop &o) {
        if (this != &o) {
            size_ = 0;
            append(o.data(), o.size_);
        }
        return *this;
    }
    IndexLoop &operator=(IndexLoop &&o) noexcept {
        if (this != &o) {
            release();
            take(o);
        }
        return *this;
    }
    ~IndexLoop() { release(); }

    size_t size() const { return size_; }
    bool empty() const { return size_ == 0; }
    int *data() { return heap_ ? heap_ : inline_; }
    const int *data() const { return heap_ ? heap_ : inline_; }
    int &operator[](size_t i) { return data()[i]; }
    int operator[](size_t i) const { return data()[i]; }
    int *begin() { return data(); }
    int *end() { return data() + size_; }
    const int *begin() const { return data(); }
    const int *end() const { return data() + size_; }
    int front() const { return data()[0]; }
    int back() const { return data()[size_ - 1]; }

    void reserve(size_t n) {
        if (n > cap_) grow(n);
    }
    void push_back(int v) {
        if (size_ == cap_) grow(2 * size_t{cap_});
        data()[size_++] = v;
    }
    void pop_back() { --size_; }
    void clear() { size_ = 0; }
    // Shrinks, or grows with zeros.
    void resize(size_t n) {
        reserve(n);
        for (size_t i = size_; i < n; ++i) data()[i] = 0;
        size_ = static_cast<uint32_t>(n);
    }

    friend bool operator==(const IndexLoop &a, const IndexLoop &b) {
        return a.size_ == b.size_ && std::memcmp(a.data(), b.data(), a.size_ * sizeof(int)) == 0;
    }
    friend bool operator!=(const IndexLoop &a, const IndexLoop &b) { return !(a == b); }

private:
    void append(const int *v, size_t n) {
        reserve(size_ + n);
        if (n) std::memcpy(data() + size_, v, n * sizeof(int));
        size_ += static_cast<uint32_t>(n);
    }
    void grow(size_t n) {
        int *p = new int[n];
        if (size_) std::memcpy(p, data(), size_ * sizeof(int));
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
    void take(IndexLoop &o) {
        size_ = o.size_;
        if (o.heap_) {
            heap_ = o.heap_;
            cap_ = o.cap_;
            o.heap_ = nullptr;
            o.cap_ = kInline;
        } else if (size_) {
            std::memcpy(inline_, o.inline_, size_ * sizeof(int));
        }
        o.size_ = 0;
    }

    int inline_[kInline];
    int *heap_ = nullptr;
    uint32_t size_ = 0, cap_ = kInline;
};

}  // namespace fcg::geometry
