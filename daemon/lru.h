// A bounded least-recently-used map (not thread-safe: callers lock).
#pragma once

#include <cstddef>
#include <list>
#include <map>
#include <utility>

namespace fcgd {

template <typename Key, typename Value>
class Lru {
public:
    explicit Lru(std::size_t capacity) : capacity_(capacity) {}

    // The value, now the most recently used; nullptr when absent.
    Value *find(const Key &k) {
        auto it = index_.find(k);
        if (it == index_.end()) return nullptr;
        items_.splice(items_.begin(), items_, it->second);
        return &it->second->second;
    }

    void put(const Key &k, Value v) {
        if (capacity_ == 0) return;
        if (Value *old = find(k)) {
            *old = std::move(v);
            return;
        }
        items_.emplace_front(k, std::move(v));
        index_[k] = items_.begin();
        if (items_.size() > capacity_) {
            index_.erase(items_.back().first);
            items_.pop_back();
        }
    }

    std::size_t size() const { return items_.size(); }
    std::size_t capacity() const { return capacity_; }

private:
    std::size_t capacity_;
    std::list<std::pair<Key, Value>> items_;  // most recently used first
    std::map<Key, typename std::list<std::pair<Key, Value>>::iterator> index_;
};

}  // namespace fcgd
