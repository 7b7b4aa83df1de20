#pragma once
// A bounded, evenly thinned record of a stream, for plots of runs of any length: every
// `every`-th item; when it holds max_items it keeps every other one and doubles its
// stride, so that it always spans the whole stream with between max_items / 2 and
// max_items items.

#include <cstddef>
#include <span>
#include <vector>

namespace quadsim {

template <class T>
class Thinned {
 public:
  explicit Thinned(std::size_t every = 1, std::size_t max_items = 65536) : stride_(every), max_items_(max_items) {}

  void add(const T& item) {
    const std::size_t index = seen_++;
    if (index % stride_ != 0) return;
    if (kept_.size() == max_items_) {
      for (std::size_t i = 0; 2 * i < kept_.size(); ++i) kept_[i] = kept_[2 * i];
      kept_.resize((kept_.size() + 1) / 2);
      stride_ *= 2;
      if (index % stride_ != 0) return;
    }
    kept_.push_back(item);
  }

  std::span<const T> items() const { return kept_; }

 private:
  std::vector<T> kept_;
  std::size_t seen_ = 0;
  std::size_t stride_;
  std::size_t max_items_;
};

}  // namespace quadsim
