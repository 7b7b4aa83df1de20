#pragma once
// Items by index across workers, for a sweep's samples or a suite's files on a cluster:
// the root hands out indices one at a time to whichever worker asks, so that slow items
// do not idle the others, runs items itself on a second thread while it serves them, and
// keeps the results by index, so that the outputs do not depend on who ran what. How the
// messages travel is a Transport: quadsim-mpi's is MPI (apps/quadsim_mpi.cpp), the
// tests' are threads. The decoders take bytes from another process: a message that does
// not decode is a DecodeError, never a read past its end (tests/fuzz/fuzz_dispatch.cpp).

#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <ostream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "quadsim/scenario/batch/suite.hpp"

namespace quadsim {

using Bytes = std::vector<char>;

// An item's run: its result as bytes (a sample's samples.csv row, a SuiteEntry encoded).
using RunItem = std::function<Bytes(std::uint64_t k)>;

class DecodeError : public std::runtime_error {
 public:
  using runtime_error::runtime_error;
};

// What a worker sends the root: the item it ran (none in its first message) and its
// result, or what it threw; each message also asks for the next item.
struct WorkerMessage {
  std::optional<std::uint64_t> item;
  bool threw = false;
  std::string error;  // what it threw
  Bytes result;
};
Bytes encode(const WorkerMessage& m);
WorkerMessage decode_worker_message(const Bytes& bytes);

// What the table, the JUnit file and the exit code of a suite read of one run.
Bytes encode(const SuiteEntry& e);
SuiteEntry decode_suite_entry(const Bytes& bytes, const std::filesystem::path& file);

// The messages between the root and its workers, numbered 1..workers().
class Transport {
 public:
  virtual ~Transport() = default;
  virtual int workers() const = 0;
  // On the root: a message some worker sent, or none yet (it does not wait).
  virtual std::optional<std::pair<int, Bytes>> poll_worker() = 0;
  // On the root: the next item for `worker`, or none: it stops.
  virtual void send_item(int worker, std::optional<std::uint64_t> k) = 0;
  // On a worker: a message to the root, and the item the root answers with.
  virtual void send_to_root(const Bytes& message) = 0;
  virtual std::optional<std::uint64_t> receive_item() = 0;
};

// A worker: asks, runs, answers with the result, until the root says there is no more.
void serve(Transport& transport, const RunItem& run);

struct DispatchOptions {
  std::string item = "item";        // "sample", "scenario": names it in the log and errors
  std::ostream* log = nullptr;      // "ITEM k -> rank r" as each is handed out (the root is rank 0)
  std::function<void(std::uint64_t done)> on_progress = {};  // on the root's main thread
  const StopFlag* stop = nullptr;  // once set, no more items are handed out
};

// The root: every item's result, by index, run on its second thread and on the workers;
// empty for the items not handed out once `stop` is set. Throws std::runtime_error naming the item and the rank if one threw (the others are
// told to stop), or DecodeError for a worker's message that does not decode.
std::vector<Bytes> dispatch(std::uint64_t count, const RunItem& run, Transport& transport,
                            const DispatchOptions& options = {});

}  // namespace quadsim
