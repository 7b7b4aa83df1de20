#include "quadsim/scenario/batch/dispatch.hpp"

#include <atomic>
#include <chrono>
#include <cstring>
#include <mutex>
#include <thread>
#include <type_traits>

namespace quadsim {

namespace {

// --- bytes: fixed-size values in the host's layout (every rank runs the same build),
// strings and byte strings as a length then their bytes -----------------------------------

class ByteWriter {
 public:
  template <class T>
    requires std::is_arithmetic_v<T>
  ByteWriter& put(T v) {
    const char* p = reinterpret_cast<const char*>(&v);
    bytes_.insert(bytes_.end(), p, p + sizeof v);
    return *this;
  }
  ByteWriter& put(bool b) { return put(static_cast<std::uint8_t>(b)); }
  template <class Container>
    requires std::is_same_v<typename Container::value_type, char>
  ByteWriter& put(const Container& s) {
    put(static_cast<std::uint64_t>(s.size()));
    bytes_.insert(bytes_.end(), s.begin(), s.end());
    return *this;
  }
  Bytes take() { return std::move(bytes_); }

 private:
  Bytes bytes_;
};

class ByteReader {
 public:
  ByteReader(const Bytes& bytes, const char* what) : bytes_(bytes), what_(what) {}

  template <class T>
    requires std::is_arithmetic_v<T>
  T get() {
    need(sizeof(T));
    T v;
    std::memcpy(&v, bytes_.data() + at_, sizeof v);
    at_ += sizeof v;
    return v;
  }
  bool flag() {
    const std::size_t start = at_;
    const auto b = get<std::uint8_t>();
    if (b > 1) fail("a flag of " + std::to_string(b), start);
    return b == 1;
  }
  std::string text() { return sized<std::string>(); }
  Bytes bytes() { return sized<Bytes>(); }
  // The message must end here.
  void end() const {
    if (at_ != bytes_.size()) fail(std::to_string(bytes_.size() - at_) + " bytes after its end");
  }
  std::size_t at() const { return at_; }
  // The value read from byte `at` (by default, the next) is not one.
  [[noreturn]] void fail(const std::string& why, std::optional<std::size_t> at = std::nullopt) const {
    throw DecodeError(std::string(what_) + " does not decode at byte " + std::to_string(at.value_or(at_)) + ": " + why);
  }

 private:
  void need(std::uint64_t n) const {
    if (n > bytes_.size() - at_) fail("it ends " + std::to_string(bytes_.size() - at_) + " bytes in, " +
                                      std::to_string(n) + " are needed");
  }
  template <class Container>
  Container sized() {
    const auto n = get<std::uint64_t>();
    need(n);
    Container out(bytes_.begin() + static_cast<std::ptrdiff_t>(at_),
                  bytes_.begin() + static_cast<std::ptrdiff_t>(at_ + n));
    at_ += n;
    return out;
  }

  const Bytes& bytes_;
  const char* what_;
  std::size_t at_ = 0;
};

// Runs item k: its result, or what it threw.
WorkerMessage attempt(const RunItem& run, std::uint64_t k) {
  try {
    return {k, false, "", run(k)};
  } catch (const std::exception& e) {
    return {k, true, e.what(), {}};
  }
}

class Dispatch {
 public:
  Dispatch(std::uint64_t count, const RunItem& run, const DispatchOptions& options)
      : run_(run), options_(options), results_(count), recorded_(count, false) {}

  std::vector<Bytes> run(Transport& transport) {
    std::jthread local([this] { run_locally(); });
    for (int serving = transport.workers(); serving > 0;) {
      if (options_.on_progress) options_.on_progress(done_.load());
      std::optional<std::pair<int, Bytes>> message = transport.poll_worker();
      if (!message) {
        std::this_thread::sleep_for(std::chrono::microseconds(200));  // not a busy wait: a core runs items
        continue;
      }
      if (!answer(transport, message->first, message->second)) --serving;
    }
    local.join();
    if (options_.on_progress) options_.on_progress(done_.load());
    if (decode_failure_) throw DecodeError(failure_);
    if (!failure_.empty()) throw std::runtime_error(failure_);
    return std::move(results_);
  }

 private:
  // Takes a worker's result and gives it the next item; false when there is none. A
  // message that does not decode stops the run as a failed item does, so that every
  // worker is still told to stop.
  bool answer(Transport& transport, int worker, const Bytes& in) {
    try {
      record(decode_worker_message(in), worker);
    } catch (const DecodeError& e) {
      fail("a message from rank " + std::to_string(worker) + ": " + e.what(), true);
    }
    const std::optional<std::uint64_t> k = take_next(worker);
    transport.send_item(worker, k);
    return k.has_value();
  }

  void run_locally() {
    for (auto k = take_next(0); k; k = take_next(0)) record(attempt(run_, *k), 0);
  }

  // The next item for `rank`, logged; none when all are handed out, the run failed or it
  // is asked to stop.
  std::optional<std::uint64_t> take_next(int rank) {
    const std::lock_guard lock(mutex_);
    const bool stopped = options_.stop && options_.stop->load() != 0;
    if (next_ >= results_.size() || !failure_.empty() || stopped) return std::nullopt;
    if (options_.log) *options_.log << options_.item << ' ' << next_ << " -> rank " << rank << '\n' << std::flush;
    return next_++;
  }

  void record(WorkerMessage m, int rank) {
    if (!m.item) return;  // a first request
    const std::lock_guard lock(mutex_);
    const std::uint64_t k = *m.item;
    if (k >= results_.size() || recorded_[k]) {
      fail_locked("rank " + std::to_string(rank) + " answers for " + options_.item + " " + std::to_string(k) +
                      ", which it was not given",
                  true);
      return;
    }
    if (m.threw) {
      fail_locked(options_.item + " " + std::to_string(k) + " on rank " + std::to_string(rank) +
                      " could not run: " + m.error,
                  false);
    }
    results_[k] = std::move(m.result);
    recorded_[k] = true;
    ++done_;
  }

  void fail(const std::string& why, bool decode) {
    const std::lock_guard lock(mutex_);
    fail_locked(why, decode);
  }
  void fail_locked(const std::string& why, bool decode) {
    if (!failure_.empty()) return;  // the first failure is the one reported
    failure_ = why;
    decode_failure_ = decode;
  }

  const RunItem& run_;
  const DispatchOptions& options_;
  std::vector<Bytes> results_;
  std::vector<bool> recorded_;  // under mutex_, as are next_ and the failure
  std::mutex mutex_;
  std::uint64_t next_ = 0;
  std::atomic<std::uint64_t> done_{0};
  std::string failure_;
  bool decode_failure_ = false;
};

}  // namespace

Bytes encode(const WorkerMessage& m) {
  ByteWriter w;
  w.put(m.item.has_value()).put(m.item.value_or(0)).put(m.threw).put(m.error).put(m.result);
  return w.take();
}

WorkerMessage decode_worker_message(const Bytes& bytes) {
  ByteReader r(bytes, "a worker's message");
  WorkerMessage m;
  const bool has_item = r.flag();
  const auto item = r.get<std::uint64_t>();
  if (has_item) m.item = item;
  m.threw = r.flag();
  m.error = r.text();
  m.result = r.bytes();
  r.end();
  return m;
}

Bytes encode(const SuiteEntry& e) {
  ByteWriter w;
  w.put(e.report.has_value()).put(e.error);
  if (!e.report) return w.take();
  const RunReport& r = *e.report;
  w.put(r.name).put(static_cast<std::int32_t>(r.outcome)).put(static_cast<std::int32_t>(r.stop_signal));
  w.put(r.status.t_s).put(r.status.detail).put(r.wall_time_s);
  w.put(static_cast<std::uint64_t>(r.expectations.size()));
  for (const ExpectationResult& x : r.expectations) w.put(x.label).put(x.passed).put(x.measured).put(x.detail);
  return w.take();
}

SuiteEntry decode_suite_entry(const Bytes& bytes, const std::filesystem::path& file) {
  ByteReader r(bytes, "a suite entry");
  SuiteEntry e{file, std::nullopt, ""};
  const bool ran = r.flag();
  e.error = r.text();
  if (ran) {
    RunReport& report = e.report.emplace();
    report.file = file;
    report.name = r.text();
    const std::size_t outcome_at = r.at();
    const auto outcome = r.get<std::int32_t>();
    if (outcome < 0 || static_cast<std::size_t>(outcome) >= EnumNames<Outcome>::names.size()) {
      r.fail("no outcome is numbered " + std::to_string(outcome), outcome_at);
    }
    report.outcome = static_cast<Outcome>(outcome);
    report.stop_signal = r.get<std::int32_t>();
    report.status.t_s = r.get<double>();
    report.status.detail = r.text();
    report.wall_time_s = r.get<double>();
    const std::size_t count_at = r.at();
    const auto n = r.get<std::uint64_t>();
    // Each expectation takes at least 25 bytes: no count can claim more than fit.
    if (n > bytes.size() / 25) r.fail(std::to_string(n) + " expectations cannot fit", count_at);
    report.expectations.resize(n);
    for (ExpectationResult& x : report.expectations) {
      x.label = r.text();
      x.passed = r.flag();
      x.measured = r.get<double>();
      x.detail = r.text();
    }
  }
  r.end();
  return e;
}

void serve(Transport& transport, const RunItem& run) {
  Bytes out = encode(WorkerMessage{});
  while (true) {
    transport.send_to_root(out);
    const std::optional<std::uint64_t> k = transport.receive_item();
    if (!k) return;
    out = encode(attempt(run, *k));
  }
}

std::vector<Bytes> dispatch(std::uint64_t count, const RunItem& run, Transport& transport,
                            const DispatchOptions& options) {
  return Dispatch(count, run, options).run(transport);
}

}  // namespace quadsim
