// libFuzzer target on the dispatcher's decoders (scenario/batch/dispatch.hpp), which read
// what another process sent: any bytes decode, or are one DecodeError. The first byte
// picks the decoder (even: a worker's message, odd: a suite entry), the rest is the
// message; tests/data/fuzz_dispatch holds one valid message of each.
//
//   run: build-fuzz/tests/fuzz/fuzz_dispatch corpus/ tests/data/fuzz_dispatch -max_total_time=60

#include <cstddef>
#include <cstdint>

#include "quadsim/scenario/batch/dispatch.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const quadsim::Bytes message(data + 1, data + size);
  try {
    if (data[0] % 2 == 0) {
      quadsim::decode_worker_message(message);
    } else {
      quadsim::decode_suite_entry(message, "fuzz.yaml");
    }
  } catch (const quadsim::DecodeError&) {
    // The one way a bad message may fail.
  }
  return 0;
}
