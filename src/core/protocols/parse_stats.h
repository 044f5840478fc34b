// What a protocol parser accepted and what it rejected, by reason, so a source can show a surveyor
// why a stream is not producing samples (wrong baud rate, wrong protocol, a noisy cable).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace lodestone {

// Why an item (a line, a packet, a notification or a byte) was rejected. Text parsers count lines,
// binary parsers count packets, except GarbageBytes, which counts single bytes skipped to resync.
enum class RejectReason : std::uint8_t {
  Checksum,         // checksum or CRC missing or wrong
  BadNumber,        // a field that is not a number
  FieldCount,       // too few or too many fields for the record type
  OutOfRange,       // outside the wire type (int16 overflow) or physically absurd
  NanOrInf,         // "nan", "inf" and alike (Arduino prints them for a failed sensor read)
  OverlongLine,     // longer than the line buffer; discarded up to the next line end
  UnknownLine,      // a text line no record type of this protocol starts with
  NonTextLine,      // a line holding control or non-ASCII bytes: usually a wrong baud rate
  TruncatedPacket,  // a packet or notification shorter than its layout
  OversizedPacket,  // a notification longer than its layout
  GarbageBytes,     // bytes outside any frame, skipped while resynchronising
  UnknownChannel,   // a Shimmer3 channel whose size is unknown, so packets cannot be framed
  NoChannelMap,     // Shimmer3 data before an inquiry response told the layout (per 0x00 byte)
};
inline constexpr std::size_t kRejectReasonCount = 13;

// Stable lower-case names ("checksum", "bad_number", ...) for logs, JSON and the GUI.
std::string_view reject_reason_name(RejectReason r);

struct ParseStats {
  std::uint64_t accepted = 0;  // samples emitted
  std::uint64_t records = 0;   // other records emitted: calibration echoes, device events
  std::uint64_t ignored = 0;   // understood but carrying no sample (comments, other record types)
  std::uint64_t banner = 0;    // unknown text lines before the first sample (a sketch's start-up text)
  std::array<std::uint64_t, kRejectReasonCount> rejected{};

  void reject(RejectReason r, std::uint64_t n = 1) { rejected[static_cast<std::size_t>(r)] += n; }
  std::uint64_t count(RejectReason r) const { return rejected[static_cast<std::size_t>(r)]; }
  std::uint64_t total_rejected() const;
  ParseStats& operator+=(const ParseStats& o);
  friend bool operator==(const ParseStats&, const ParseStats&) = default;
  // "accepted 12, ignored 1, banner 2, checksum 2, bad_number 1": non-zero counters only.
  std::string summary() const;
};

}  // namespace lodestone
