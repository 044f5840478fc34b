// The base of every byte transport (serial, Bluetooth RFCOMM, BLE UART): a subclass moves bytes in
// with ingest(); this class owns the protocol parser (chosen by the user or auto-detected from the
// first lines), emits samples, MotionCal calibration echoes and device events, and keeps the
// per-source statistics. Transports stay free of parsing: one parser per stream, wherever the bytes come from.
#pragma once

#include <memory>
#include <optional>

#include <QByteArray>
#include <QMetaType>

#include "protocols_for_qt.h"
#include "sample_source.h"

Q_DECLARE_METATYPE(lodestone::CalibrationEcho)
Q_DECLARE_METATYPE(lodestone::DeviceEvent)

namespace lodestone::sensors {

class ParsedStreamSource : public SampleSource {
  Q_OBJECT

 public:
  explicit ParsedStreamSource(QObject* parent = nullptr);
  ~ParsedStreamSource() override;

  // A fixed protocol (manual override), or nullopt to detect a line protocol from the first lines.
  // Takes effect at once: partial input is dropped, counters are kept. Throws std::invalid_argument
  // for options make_parser() rejects.
  void setProtocol(std::optional<lodestone::ProtocolOptions> protocol);
  bool autoDetect() const { return !manual_; }
  // The protocol in use (manual or detected); nullopt while still detecting.
  std::optional<lodestone::ProtocolKind> activeProtocol() const;
  // The last detection (empty reason before one finished).
  const lodestone::Detection& detection() const { return detection_; }

  SourceStatistics statistics() const override;

 signals:
  void calibrationEchoReceived(const lodestone::CalibrationEcho& echo);
  void deviceEventReceived(const lodestone::DeviceEvent& event);
  // Auto-detection chose a protocol (key as in URIs) for the reason given.
  void protocolDetected(const QString& key, const QString& reason);

 protected:
  // Bytes from the device, stamped with the host time of arrival.
  void ingest(const QByteArray& bytes);
  // Forgets partial input and device state, and restarts detection when detecting (a reconnect).
  void resetStream();
  // Called for each device event before it is emitted: transports sequence commands on these
  // (the Shimmer3 start-up exchange). The default does nothing.
  virtual void handleDeviceEvent(const lodestone::DeviceEvent& event);
  void countReconnect() { ++reconnects_; }

 private:
  void feedParser(const std::uint8_t* data, std::size_t size, double t);
  void deliver();

  bool manual_ = false;
  std::optional<lodestone::ProtocolOptions> options_;
  std::unique_ptr<lodestone::StreamParser> parser_;
  lodestone::ProtocolDetector detector_;
  lodestone::Detection detection_;
  lodestone::ParseStats retired_stats_;  // counters of parsers replaced by setProtocol()
  lodestone::ParseOutput out_;
  std::uint64_t bytes_ = 0;
  std::uint64_t reconnects_ = 0;
  std::uint64_t undetected_bytes_ = 0;   // bytes in which no protocol was recognised
};

}  // namespace lodestone::sensors
