// libFuzzer target for ProtocolDetector: detection on arbitrary bytes must stay within its byte
// budget, and the chosen parser must take the buffered bytes (the serial source's hand-over).
#include "fuzz_harness.h"
#include "protocols/protocol_detector.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace lodestone;
  DetectorOptions opts;
  opts.max_bytes = 2048;
  ProtocolDetector d(opts);
  std::size_t taken = 0;
  for (std::size_t i = 0; i < size && !d.done();) {
    const std::size_t n = 1 + (data[i] % 97);
    const std::size_t chunk = n < size - i ? n : size - i;
    const std::size_t t = d.feed(std::span(data + i, chunk));
    fuzz::check(t <= chunk, "taken <= offered");
    taken += t;
    i += t;
    if (t < chunk) break;  // decided, or the budget is full
  }
  fuzz::check(d.buffered().size() == taken, "buffered == taken");
  fuzz::check(d.buffered().size() <= opts.max_bytes, "within the byte budget");
  const Detection r = d.result();
  fuzz::check(r.confidence >= 0.0 && r.confidence <= 1.0, "confidence in 0..1");
  if (r.protocol) {
    auto p = make_parser(*r.protocol);
    ParseOutput out;
    p->feed(d.buffered(), 0.0, out);
    p->feed(std::span(data + taken, size - taken), 0.0, out);
    fuzz::check_output(*p, out);
  }
  return 0;
}
