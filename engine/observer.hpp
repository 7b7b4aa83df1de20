#pragma once
// Observers watch a run without changing it: a telemetry recorder, a video, a monitor of
// expectations. The caller attaches them to a SimData; a tick calls only the ones that
// are due, so that with none attached a tick does no logging work at all, and a run can
// go many ticks between two calls.

#include <cstdint>
#include <limits>
#include <vector>

namespace quadsim {

struct SimModel;
struct SimData;

inline constexpr std::int64_t kNeverTick = std::numeric_limits<std::int64_t>::max();

class Observer {
 public:
  virtual ~Observer() = default;
  // Sees the data at a tick it asked for, and returns the next tick it wants to see
  // (> data.tick), or kNeverTick. It is first called when attached and after each reset,
  // at the data's tick then; later calls come after act() has reached the tick asked for.
  virtual std::int64_t observe(const SimModel& model, const SimData& data) = 0;
  // After every tick in which a contact began or ended (data.contacts holds the events).
  virtual void observe_contacts(const SimModel& model, const SimData& data);
};

// The observers attached to one SimData, in the order attached, with when each is due.
class ObserverList {
 public:
  // The observer sees the data now; it must outlive the attachment.
  void attach(const SimModel& model, const SimData& data, Observer& observer);
  void detach(const Observer& observer);
  // Every observer sees the data now (after a reset).
  void restart(const SimModel& model, const SimData& data);
  // After act() reached `tick` (data.tick): the observers due, and every observer's
  // observe_contacts if a contact began or ended. One comparison when nothing is due.
  void after_tick(const SimModel& model, const SimData& data, std::int64_t tick, bool contacts_changed) {
    if (next_tick_ <= tick || (contacts_changed && !entries_.empty())) notify(model, data, tick, contacts_changed);
  }
  bool empty() const { return entries_.empty(); }

 private:
  struct Entry {
    Observer* observer;
    std::int64_t next_tick;
  };
  void notify(const SimModel& model, const SimData& data, std::int64_t tick, bool contacts_changed);
  void update_next_tick();

  std::vector<Entry> entries_;
  std::int64_t next_tick_ = kNeverTick;  // the earliest entry's
};

// data.observers.attach(model, data, observer).
void attach(const SimModel& model, SimData& data, Observer& observer);

}  // namespace quadsim
