// Source URIs: the one text form that names a sensor everywhere (the CLI's --source, saved
// calibrations, the Sensor page's "copy URI"), parsed into a struct with clear errors, and the
// factory that builds the matching SampleSource.
//
//   serial:/dev/ttyUSB0?baud=115200&protocol=motioncal     any device path, pseudo-terminals too
//   serial:/dev/ttyACM0?protocol=numeric&columns=0,1,2&unit=gauss&sep=tab
//   bt:00:11:22:33:44:55?protocol=shimmer3                   Bluetooth Classic (SPP)
//   ble:C0:11:22:33:44:55?profile=thingy52                   Bluetooth Low Energy
//   replay:/data/walk.csv?speed=4                            raw log or walk CSV; speed 0 = at once
//   sim:demo?rate=50&noise=0.5&offset=10,-5,3                demo-site simulator, hard iron in uT
#pragma once

#include <memory>
#include <optional>

#include <QMap>
#include <QString>

#include "protocols_for_qt.h"
#include "simulated_source.h"

namespace lodestone::sensors {

class SampleSource;

struct SourceUri {
  enum class Kind { Serial, BluetoothClassic, BluetoothLe, Replay, Simulator };

  Kind kind = Kind::Simulator;
  QString text;                   // as given
  QString target;                 // device path, Bluetooth address, file, or simulator site
  QMap<QString, QString> query;   // every key=value as given (decoded)

  // serial (and bt: for line protocols)
  qint32 baud = 115200;
  std::optional<lodestone::ProtocolOptions> protocol;  // nullopt: detect from the first lines
  // ble
  QString profile;                // "thingy52", "uart", "gatt", ...
  // replay
  double speed = 1.0;             // 1 real time, 0 as fast as possible
  // sim
  SimulationParams sim;
};

// Scheme names: "serial", "bt", "ble", "replay", "sim". Returns nullopt and sets *error (when
// given) to a sentence naming the problem: unknown scheme or key, bad number, missing target.
std::optional<SourceUri> parseSourceUri(const QString& text, QString* error = nullptr);

// "motioncal", or "auto" while detecting.
QString protocolKey(const std::optional<lodestone::ProtocolOptions>& protocol);

// The source for a parsed URI (not started), or nullptr with *error set (a replay file that does
// not load, a transport not built into this program).
std::unique_ptr<SampleSource> makeSource(const SourceUri& uri, QString* error = nullptr);

}  // namespace lodestone::sensors
