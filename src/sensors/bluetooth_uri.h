// The bt: and ble: branches of makeSource(): the options of the Bluetooth sources read from a
// parsed source URI, with a sentence naming any bad or unknown option.
//
//   bt:ADDR?protocol=shimmer3[&rate=51.2][&calibration=device|datasheet][&timeout=15][&reconnect=30]
//   bt:ADDR?protocol=motioncal|...|auto           a line protocol over an SPP serial bridge
//   ble:ADDR?profile=thingy52[&random=1]
//   ble:ADDR?profile=nus[&protocol=motioncal|...|auto, with its options as for serial:]
//   ble:ADDR?profile=sciencejournal               Arduino Science Journal (3 x float32 uT)
//   ble:ADDR?profile=gatt&char=UUID[&service=UUID][&type=float32|int16|uint16|int32][&count=3]
//            [&mag=0,1,2][&unit=ut|nt|gauss|mg|counts][&counts_per_ut=..][&accel=3,4,5][&accel_unit=g|ms2]
#pragma once

#include <memory>

#include <QString>

#include "source_uri.h"

namespace lodestone::sensors {

class SampleSource;

// The source for a bt: or ble: URI (not started), or nullptr with *error set.
std::unique_ptr<SampleSource> makeBluetoothSource(const SourceUri& uri, QString* error);

}  // namespace lodestone::sensors
