// The dispatcher of items across workers (scenario/batch/dispatch.hpp) over threads: the
// results by index whatever ran them, each item once, a failing item and a message that
// does not decode stopping every worker; and its messages' decoders, which take bytes
// from another process: every truncation and every trailing byte is a DecodeError.

#include <gtest/gtest.h>

#include <atomic>
#include <condition_variable>
#include <deque>
#include <fstream>
#include <iterator>
#include <mutex>
#include <sstream>
#include <thread>

#include "quadsim/scenario/batch/dispatch.hpp"

namespace quadsim {
namespace {

// The root's and the workers' ends of in-process queues.
class Links {
 public:
  explicit Links(int workers) : inboxes_(static_cast<std::size_t>(workers) + 1) {}

  class Root final : public Transport {
   public:
    explicit Root(Links& links) : l_(links) {}
    int workers() const override { return static_cast<int>(l_.inboxes_.size()) - 1; }
    std::optional<std::pair<int, Bytes>> poll_worker() override {
      const std::lock_guard lock(l_.mutex_);
      if (l_.to_root_.empty()) return std::nullopt;
      auto m = std::move(l_.to_root_.front());
      l_.to_root_.pop_front();
      return m;
    }
    void send_item(int worker, std::optional<std::uint64_t> k) override {
      const std::lock_guard lock(l_.mutex_);
      l_.inboxes_[static_cast<std::size_t>(worker)].push_back(k);
      l_.arrived_.notify_all();
    }
    void send_to_root(const Bytes&) override { throw std::logic_error("the root sends to no root"); }
    std::optional<std::uint64_t> receive_item() override { throw std::logic_error("the root gets no items"); }

   private:
    Links& l_;
  };

  class Worker final : public Transport {
   public:
    Worker(Links& links, int id) : l_(links), id_(id) {}
    int workers() const override { return 0; }
    std::optional<std::pair<int, Bytes>> poll_worker() override { throw std::logic_error("a worker polls none"); }
    void send_item(int, std::optional<std::uint64_t>) override { throw std::logic_error("a worker sends no items"); }
    void send_to_root(const Bytes& message) override {
      const std::lock_guard lock(l_.mutex_);
      l_.to_root_.emplace_back(id_, message);
    }
    std::optional<std::uint64_t> receive_item() override {
      std::unique_lock lock(l_.mutex_);
      auto& inbox = l_.inboxes_[static_cast<std::size_t>(id_)];
      l_.arrived_.wait(lock, [&] { return !inbox.empty(); });
      const auto k = inbox.front();
      inbox.pop_front();
      return k;
    }

   private:
    Links& l_;
    int id_;
  };

 private:
  std::mutex mutex_;
  std::condition_variable arrived_;
  std::deque<std::pair<int, Bytes>> to_root_;
  std::vector<std::deque<std::optional<std::uint64_t>>> inboxes_;
};

Bytes text_bytes(const std::string& s) { return Bytes(s.begin(), s.end()); }

// `workers` threads serving, the root dispatching `count` items of `run`.
std::vector<Bytes> dispatch_on_threads(int workers, std::uint64_t count, const RunItem& run,
                                       const DispatchOptions& options = {}) {
  Links links(workers);
  std::vector<std::jthread> threads;
  for (int i = 1; i <= workers; ++i) {
    threads.emplace_back([&links, &run, i] {
      Links::Worker end(links, i);
      serve(end, run);
    });
  }
  Links::Root root(links);
  return dispatch(count, run, root, options);
}

TEST(Dispatch, ResultsAreByIndexAndEachItemRunsOnce) {
  constexpr std::uint64_t kItems = 200;
  std::vector<std::atomic<int>> runs(kItems);
  const RunItem run = [&](std::uint64_t k) {
    ++runs[k];
    if (k % 7 == 0) std::this_thread::sleep_for(std::chrono::microseconds(300));  // slow items
    return text_bytes(std::to_string(k * k));
  };
  std::ostringstream log;
  std::uint64_t last_progress = 0;
  const std::vector<Bytes> results =
      dispatch_on_threads(3, kItems, run, {"sample", &log, [&](std::uint64_t done) { last_progress = done; }});
  ASSERT_EQ(results.size(), kItems);
  for (std::uint64_t k = 0; k < kItems; ++k) {
    EXPECT_EQ(results[k], text_bytes(std::to_string(k * k))) << k;
    EXPECT_EQ(runs[k].load(), 1) << k;
  }
  EXPECT_EQ(last_progress, kItems);
  std::istringstream lines(log.str());
  std::string line;
  std::uint64_t logged = 0;
  for (; std::getline(lines, line); ++logged) EXPECT_EQ(line.rfind("sample " + std::to_string(logged) + " -> rank ", 0), 0u) << line;
  EXPECT_EQ(logged, kItems);
  EXPECT_EQ(dispatch_on_threads(0, kItems, [](std::uint64_t k) { return text_bytes(std::to_string(k * k)); }), results)
      << "the root alone gives the same results";
}

TEST(Dispatch, AnItemThatThrowsStopsEveryWorkerAndIsNamed) {
  const RunItem run = [](std::uint64_t k) {
    if (k == 17) throw std::runtime_error("boom");
    return text_bytes("ok");
  };
  try {
    dispatch_on_threads(2, 100, run, {.item = "scenario"});
    FAIL() << "it should throw";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind("scenario 17 on rank ", 0), 0u) << what;
    EXPECT_NE(what.find(" could not run: boom"), std::string::npos) << what;
  }
}

TEST(Dispatch, AMessageThatDoesNotDecodeStopsTheRun) {
  Links links(2);
  std::jthread honest([&links] {
    Links::Worker end(links, 1);
    serve(end, [](std::uint64_t) { return text_bytes("fine"); });
  });
  std::jthread corrupt([&links] {
    Links::Worker end(links, 2);
    end.send_to_root(text_bytes("garbage"));
    while (end.receive_item()) end.send_to_root(text_bytes("garbage"));
  });
  Links::Root root(links);
  try {
    dispatch(50, [](std::uint64_t) { return text_bytes("fine"); }, root);
    FAIL() << "it should throw";
  } catch (const DecodeError& e) {
    EXPECT_EQ(std::string(e.what()),
              "a message from rank 2: a worker's message does not decode at byte 0: a flag of 103");
  }
}

TEST(DispatchMessages, RoundTrip) {
  const WorkerMessage m{42, true, "it threw", text_bytes("partial")};
  const WorkerMessage back = decode_worker_message(encode(m));
  EXPECT_EQ(back.item, std::optional<std::uint64_t>(42));
  EXPECT_TRUE(back.threw);
  EXPECT_EQ(back.error, "it threw");
  EXPECT_EQ(back.result, text_bytes("partial"));
  EXPECT_FALSE(decode_worker_message(encode(WorkerMessage{})).item.has_value());

  SuiteEntry e{"a.yaml", RunReport{}, ""};
  e.report->name = "gap";
  e.report->outcome = Outcome::diverged;
  e.report->status.t_s = 1.25;
  e.report->status.detail = "runaway";
  e.report->wall_time_s = 0.5;
  e.report->expectations = {{"no_collision", false, 0.1, "hit wall_left"}, {"max_tilt", true, 3.5, ""}};
  const SuiteEntry d = decode_suite_entry(encode(e), "a.yaml");
  ASSERT_TRUE(d.report.has_value());
  EXPECT_EQ(d.report->name, "gap");
  EXPECT_EQ(d.report->outcome, Outcome::diverged);
  EXPECT_EQ(d.report->status.t_s, 1.25);
  EXPECT_EQ(d.report->status.detail, "runaway");
  ASSERT_EQ(d.report->expectations.size(), 2u);
  EXPECT_EQ(d.report->expectations[0].detail, "hit wall_left");
  EXPECT_EQ(d.report->expectations[1].measured, 3.5);
  const SuiteEntry not_run = decode_suite_entry(encode(SuiteEntry{"b.yaml", std::nullopt, "bad key"}), "b.yaml");
  EXPECT_FALSE(not_run.report.has_value());
  EXPECT_EQ(not_run.error, "bad key");
}

TEST(DispatchMessages, EveryTruncationAndTrailingByteIsADecodeError) {
  SuiteEntry e{"a.yaml", RunReport{}, ""};
  e.report->expectations = {{"no_collision", true, 0.0, "clear"}};
  const Bytes entry = encode(e), message = encode(WorkerMessage{3, false, "", entry});
  for (std::size_t n = 0; n < message.size(); ++n) {
    EXPECT_THROW(decode_worker_message(Bytes(message.begin(), message.begin() + static_cast<std::ptrdiff_t>(n))),
                 DecodeError)
        << n;
  }
  for (std::size_t n = 0; n < entry.size(); ++n) {
    EXPECT_THROW(decode_suite_entry(Bytes(entry.begin(), entry.begin() + static_cast<std::ptrdiff_t>(n)), "a.yaml"),
                 DecodeError)
        << n;
  }
  Bytes longer = message;
  longer.push_back('x');
  try {
    decode_worker_message(longer);
    FAIL();
  } catch (const DecodeError& err) {
    EXPECT_EQ(std::string(err.what()),
              "a worker's message does not decode at byte " + std::to_string(message.size()) + ": 1 bytes after its end");
  }
  Bytes huge_count = encode(SuiteEntry{"c.yaml", RunReport{}, ""});
  std::fill(huge_count.end() - 8, huge_count.end(), '\xff');  // the expectations' count
  EXPECT_THROW(decode_suite_entry(huge_count, "c.yaml"), DecodeError);
}

// The fuzz target's seeds (tests/fuzz/fuzz_dispatch.cpp): a byte choosing the decoder,
// then a message it decodes.
Bytes seed(const std::string& name) {
  std::ifstream in(std::filesystem::path(QUADSIM_TEST_DATA_DIR) / "fuzz_dispatch" / name, std::ios::binary);
  Bytes all((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_FALSE(all.empty()) << name;
  return all.empty() ? all : Bytes(all.begin() + 1, all.end());
}

TEST(DispatchMessages, TheFuzzSeedsAreValidMessages) {
  const WorkerMessage m = decode_worker_message(seed("worker_message.bin"));
  EXPECT_EQ(m.item, std::optional<std::uint64_t>(3));
  EXPECT_EQ(std::string(m.result.begin(), m.result.end()), "3,1,0,0,pd,ok,1\n");
  const SuiteEntry e = decode_suite_entry(seed("suite_entry.bin"), "gap.yaml");
  ASSERT_TRUE(e.report.has_value());
  EXPECT_EQ(e.report->outcome, Outcome::failed_expectations);
  ASSERT_EQ(e.report->expectations.size(), 2u);
  EXPECT_EQ(e.report->expectations[0].detail, "contact with wall_left at t = 2.1 s");
}

}  // namespace
}  // namespace quadsim
