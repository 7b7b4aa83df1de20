#include "quadsim/engine/observer.hpp"

#include <algorithm>

#include "quadsim/engine/sim.hpp"

namespace quadsim {

void Observer::observe_contacts(const SimModel&, const SimData&) {}

void ObserverList::attach(const SimModel& model, const SimData& data, Observer& observer) {
  entries_.push_back({&observer, observer.observe(model, data)});
  update_next_tick();
}

void ObserverList::detach(const Observer& observer) {
  std::erase_if(entries_, [&](const Entry& e) { return e.observer == &observer; });
  update_next_tick();
}

void ObserverList::restart(const SimModel& model, const SimData& data) {
  for (Entry& e : entries_) e.next_tick = e.observer->observe(model, data);
  update_next_tick();
}

void ObserverList::notify(const SimModel& model, const SimData& data, std::int64_t tick, bool contacts_changed) {
  for (Entry& e : entries_) {
    if (contacts_changed) e.observer->observe_contacts(model, data);
    if (e.next_tick <= tick) e.next_tick = e.observer->observe(model, data);
  }
  update_next_tick();
}

void ObserverList::update_next_tick() {
  next_tick_ = kNeverTick;
  for (const Entry& e : entries_) next_tick_ = std::min(next_tick_, e.next_tick);
}

void attach(const SimModel& model, SimData& data, Observer& observer) { data.observers.attach(model, data, observer); }

}  // namespace quadsim
