// libFuzzer target for VectorNavParser: arbitrary bytes, whole and split, must never crash, hang or
// disagree with themselves (see fuzz_harness.h).
#include "fuzz_harness.h"
#include "protocols/vectornav_parser.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return lodestone::fuzz::fuzz_stream(data, size, [] { return std::make_unique<lodestone::VectorNavParser>(lodestone::VectorNavOptions{}); });
}
