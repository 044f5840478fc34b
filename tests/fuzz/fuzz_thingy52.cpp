// libFuzzer target for Thingy52RawDecoder: arbitrary bytes, whole and split, must never crash, hang or
// disagree with themselves (see fuzz_harness.h).
#include "fuzz_harness.h"
#include "protocols/thingy52_decoder.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return lodestone::fuzz::fuzz_packets(data, size, [] { return std::make_unique<lodestone::Thingy52RawDecoder>(lodestone::Thingy52Options{}); });
}
