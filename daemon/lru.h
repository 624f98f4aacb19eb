// A bounded least-recently-used map (not thread-safe: callers lock),
// bounded by its number of items and by the sum of their costs (bytes, for
// the reply cache: answers differ in size by 10^5, from a refusal to 10,000
// grasps, and a count alone let 4096 of them reach gigabytes).
#pragma once

#include <cstddef>
#include <cstdint>
#include <list>
#include <map>
#include <tuple>
#include <utility>

namespace fcgd {

template <typename Key, typename Value>
class Lru {
public:
    explicit Lru(std::size_t capacity, std::size_t max_cost = SIZE_MAX) : capacity_(capacity), max_cost_(max_cost) {}

    // The value, now the most recently used; nullptr when absent.
    Value *find(const Key &k) {
        auto it = index_.find(k);
        if (it == index_.end()) return nullptr;
        items_.splice(items_.begin(), items_, it->second);
        return &std::get<1>(*it->second);
    }

    // Keep v (replacing k's value), then drop the least recently used while
    // over either bound; an item costing more than max_cost alone is not kept.
    void put(const Key &k, Value v, std::size_t cost = 1) {
        if (capacity_ == 0 || cost > max_cost_) {
            erase(k);
            return;
        }
        erase(k);
        items_.emplace_front(k, std::move(v), cost);
        index_[k] = items_.begin();
        cost_ += cost;
        while (items_.size() > capacity_ || cost_ > max_cost_) erase(std::get<0>(items_.back()));
    }

    std::size_t size() const { return items_.size(); }
    std::size_t capacity() const { return capacity_; }
    std::size_t cost() const { return cost_; }

private:
    void erase(const Key &k) {
        auto it = index_.find(k);
        if (it == index_.end()) return;
        cost_ -= std::get<2>(*it->second);
        items_.erase(it->second);
        index_.erase(it);
    }
    std::size_t capacity_, max_cost_, cost_ = 0;
    std::list<std::tuple<Key, Value, std::size_t>> items_;  // most recently used first
    std::map<Key, typename std::list<std::tuple<Key, Value, std::size_t>>::iterator> index_;
};

}  // namespace fcgd
