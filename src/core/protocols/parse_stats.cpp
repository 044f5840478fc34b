// Reason names and the arithmetic of parser statistics.
// The names are part of the JSON output of `lodestone-cli sensor-test`, so they never change.
#include "protocols/parse_stats.h"

namespace lodestone {

std::string_view reject_reason_name(RejectReason r) {
  switch (r) {
    case RejectReason::Checksum: return "checksum";
    case RejectReason::BadNumber: return "bad_number";
    case RejectReason::FieldCount: return "field_count";
    case RejectReason::OutOfRange: return "out_of_range";
    case RejectReason::NanOrInf: return "nan_or_inf";
    case RejectReason::OverlongLine: return "overlong_line";
    case RejectReason::UnknownLine: return "unknown_line";
    case RejectReason::NonTextLine: return "non_text_line";
    case RejectReason::TruncatedPacket: return "truncated_packet";
    case RejectReason::OversizedPacket: return "oversized_packet";
    case RejectReason::GarbageBytes: return "garbage_bytes";
    case RejectReason::UnknownChannel: return "unknown_channel";
    case RejectReason::NoChannelMap: return "no_channel_map";
  }
  return "unknown";
}

std::uint64_t ParseStats::total_rejected() const {
  std::uint64_t n = 0;
  for (std::uint64_t c : rejected) n += c;
  return n;
}

ParseStats& ParseStats::operator+=(const ParseStats& o) {
  accepted += o.accepted;
  records += o.records;
  ignored += o.ignored;
  banner += o.banner;
  for (std::size_t i = 0; i < kRejectReasonCount; ++i) rejected[i] += o.rejected[i];
  return *this;
}

std::string ParseStats::summary() const {
  std::string s = "accepted " + std::to_string(accepted);
  if (records) s += ", records " + std::to_string(records);
  if (ignored) s += ", ignored " + std::to_string(ignored);
  if (banner) s += ", banner " + std::to_string(banner);
  for (std::size_t i = 0; i < kRejectReasonCount; ++i) {
    if (rejected[i] == 0) continue;
    s += ", ";
    s += reject_reason_name(static_cast<RejectReason>(i));
    s += ' ';
    s += std::to_string(rejected[i]);
  }
  return s;
}

}  // namespace lodestone
