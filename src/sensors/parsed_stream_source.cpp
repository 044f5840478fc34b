// ParsedStreamSource: detection buffers the first bytes, then replays them into the chosen parser so
// no sample is lost; afterwards bytes go straight to the parser. A stream in which no protocol is
// recognised is reported once per attempt and detection starts over (a device may print a long
// banner, or the baud rate may be fixed by the user meanwhile).
#include "parsed_stream_source.h"

#include <string>

namespace lodestone::sensors {

ParsedStreamSource::ParsedStreamSource(QObject* parent) : SampleSource(parent) {
  qRegisterMetaType<lodestone::CalibrationEcho>("lodestone::CalibrationEcho");
  qRegisterMetaType<lodestone::DeviceEvent>("lodestone::DeviceEvent");
}

ParsedStreamSource::~ParsedStreamSource() = default;

void ParsedStreamSource::setProtocol(std::optional<lodestone::ProtocolOptions> protocol) {
  std::unique_ptr<lodestone::StreamParser> next;
  if (protocol) next = lodestone::make_parser(*protocol);  // may throw: leave the state untouched
  if (parser_) retired_stats_ += parser_->stats();
  parser_ = std::move(next);
  manual_ = protocol.has_value();
  options_ = std::move(protocol);
  detector_.reset();
  detection_ = {};
}

std::optional<lodestone::ProtocolKind> ParsedStreamSource::activeProtocol() const {
  if (!parser_ || !options_) return std::nullopt;
  return options_->kind;
}

SourceStatistics ParsedStreamSource::statistics() const {
  SourceStatistics s = SampleSource::statistics();
  s.parse = retired_stats_;
  if (parser_) s.parse += parser_->stats();
  s.bytes = bytes_;
  s.reconnects = reconnects_;
  s.undetected_bytes = undetected_bytes_;
  if (const auto kind = activeProtocol()) s.protocol = QString::fromUtf8(lodestone::protocol_kind_key(*kind).data());
  return s;
}

void ParsedStreamSource::resetStream() {
  if (parser_) parser_->reset();
  if (!manual_) {
    if (parser_) retired_stats_ += parser_->stats();
    parser_.reset();
    options_.reset();
    detector_.reset();
  }
}

void ParsedStreamSource::handleDeviceEvent(const lodestone::DeviceEvent& event) { Q_UNUSED(event); }

void ParsedStreamSource::ingest(const QByteArray& bytes) {
  if (bytes.isEmpty()) return;
  bytes_ += static_cast<std::uint64_t>(bytes.size());
  const double t = hostSeconds();
  const auto* data = reinterpret_cast<const std::uint8_t*>(bytes.constData());
  std::size_t size = static_cast<std::size_t>(bytes.size());
  while (!parser_ && size > 0) {
    const std::size_t taken = detector_.feed(std::span(data, size));
    data += taken;
    size -= taken;
    if (!detector_.done()) return;  // everything was taken; wait for more lines
    detection_ = detector_.result();
    if (!detection_.protocol) {
      undetected_bytes_ += detector_.buffered().size();
      emit errorOccurred(tr("No known sensor protocol in the first %1 bytes (%2). Check the baud rate, or "
                            "choose the protocol by hand.")
                             .arg(detector_.buffered().size())
                             .arg(QString::fromStdString(detection_.reason)));
      detector_.reset();
      continue;
    }
    options_ = detection_.protocol;
    parser_ = lodestone::make_parser(*options_);
    const auto key = lodestone::protocol_kind_key(options_->kind);
    emit protocolDetected(QString::fromUtf8(key.data(), static_cast<qsizetype>(key.size())),
                          QString::fromStdString(detection_.reason));
    const auto held = detector_.buffered();
    const std::vector<std::uint8_t> replay(held.begin(), held.end());  // reset() below frees held
    detector_.reset();
    feedParser(replay.data(), replay.size(), t);
  }
  if (size > 0) feedParser(data, size, t);
}

void ParsedStreamSource::feedParser(const std::uint8_t* data, std::size_t size, double t) {
  if (!parser_) return;  // a receiver switched to detection in the middle of a chunk
  out_.clear();
  parser_->feed(std::span(data, size), t, out_);
  deliver();
}

void ParsedStreamSource::deliver() {
  // Move the output out first: a receiver may stop the source or change its protocol.
  lodestone::ParseOutput out;
  std::swap(out, out_);
  for (const auto& e : out.events) {
    handleDeviceEvent(e);
    emit deviceEventReceived(e);
  }
  for (const auto& c : out.calibration_echoes) emit calibrationEchoReceived(c);
  for (const auto& s : out.samples) emit sampleReceived(s);
}

}  // namespace lodestone::sensors
