// Bluetooth URI options. The line-protocol keys (protocol, columns, unit, ...) are those of
// serial: URIs, parsed by source_uri.cpp; this file adds the Bluetooth keys and rejects the rest.
#include "bluetooth_uri.h"

#include <QCoreApplication>
#include <QStringList>
#include <QUrl>

#include <cmath>
#include <stdexcept>

#include "ble_source.h"
#include "bluetooth_classic_source.h"
#include "protocols/mag_scale.h"

namespace lodestone::sensors {

namespace {

struct Bad {
  QString message;
};

QString tr(const char* text) { return QCoreApplication::translate("lodestone::sensors", text); }

// The keys source_uri.cpp reads for a line protocol.
const QStringList& protocolKeys() {
  static const QStringList keys{QStringLiteral("protocol"), QStringLiteral("columns"), QStringLiteral("accel_columns"),
                                QStringLiteral("unit"),     QStringLiteral("counts_per_ut"), QStringLiteral("sep"),
                                QStringLiteral("lines"),    QStringLiteral("checksum")};
  return keys;
}

void rejectUnknown(const SourceUri& uri, const QStringList& known, const QString& scheme) {
  for (auto it = uri.query.cbegin(); it != uri.query.cend(); ++it)
    if (!known.contains(it.key()))
      throw Bad{tr("Unknown option '%1' for a %2: source (known: %3).").arg(it.key(), scheme, known.join(QStringLiteral(", ")))};
}

double number(const SourceUri& uri, const QString& key, double lo, double hi) {
  bool ok = false;
  const double v = uri.query.value(key).toDouble(&ok);
  if (!ok || !std::isfinite(v) || v < lo || v > hi)
    throw Bad{tr("'%1=%2' must be a number from %3 to %4.").arg(key, uri.query.value(key)).arg(lo).arg(hi)};
  return v;
}

std::array<int, 3> indices(const SourceUri& uri, const QString& key) {
  const QStringList parts = uri.query.value(key).split(QLatin1Char(','));
  std::array<int, 3> idx{};
  bool ok = parts.size() == 3;
  for (int i = 0; ok && i < 3; ++i) {
    idx[static_cast<std::size_t>(i)] = parts[i].trimmed().toInt(&ok);
    ok = ok && idx[static_cast<std::size_t>(i)] >= 0;
  }
  if (!ok) throw Bad{tr("'%1=%2' needs three value indices, like %1=0,1,2.").arg(key, uri.query.value(key))};
  return idx;
}

QString uuidText(const SourceUri& uri, const QString& key) {
  const QString v = uri.query.value(key).trimmed().toLower();
  if (QBluetoothUuid(v).isNull()) throw Bad{tr("'%1=%2' is not a UUID.").arg(key, uri.query.value(key))};
  return QBluetoothUuid(v).toString(QUuid::WithoutBraces);
}

void commonKeys(const SourceUri& uri, int& timeoutMs, int& maxReconnects) {
  if (uri.query.contains(QStringLiteral("timeout")))
    timeoutMs = static_cast<int>(number(uri, QStringLiteral("timeout"), 1, 600) * 1000);
  if (uri.query.contains(QStringLiteral("reconnect")))
    maxReconnects = static_cast<int>(number(uri, QStringLiteral("reconnect"), -1, 1e6));
}

std::unique_ptr<SampleSource> classic(const SourceUri& uri) {
  BluetoothClassicOptions o;
  o.address = uri.target;
  o.protocol = uri.protocol;
  QStringList known = protocolKeys();
  known << QStringLiteral("rate") << QStringLiteral("calibration") << QStringLiteral("timeout")
        << QStringLiteral("reconnect");
  rejectUnknown(uri, known, QStringLiteral("bt"));
  const bool shimmer = o.protocol && o.protocol->kind == ProtocolKind::Shimmer3;
  for (const QString& k : {QStringLiteral("rate"), QStringLiteral("calibration")})
    if (uri.query.contains(k) && !shimmer) throw Bad{tr("'%1' applies only with protocol=shimmer3.").arg(k)};
  if (uri.query.contains(QStringLiteral("rate"))) o.shimmerRateHz = number(uri, QStringLiteral("rate"), 0.5, 1024);
  if (uri.query.contains(QStringLiteral("calibration"))) {
    const QString c = uri.query.value(QStringLiteral("calibration"));
    if (c != QLatin1String("device") && c != QLatin1String("datasheet"))
      throw Bad{tr("'calibration=%1': use device or datasheet.").arg(c)};
    o.shimmerReadCalibration = c == QLatin1String("device");
  }
  if (o.protocol && !is_line_protocol(o.protocol->kind) && !shimmer)
    throw Bad{tr("protocol=%1 is a BLE profile; use a ble: source.").arg(uri.query.value(QStringLiteral("protocol")))};
  commonKeys(uri, o.connectTimeoutMs, o.maxReconnectAttempts);
  return std::make_unique<BluetoothClassicSource>(o);
}

GattValuesOptions gattOptions(const SourceUri& uri) {
  GattValuesOptions g;
  if (!uri.query.contains(QStringLiteral("char")))
    throw Bad{tr("profile=gatt needs the notify characteristic: char=UUID.")};
  g.characteristic_uuid = uuidText(uri, QStringLiteral("char")).toStdString();
  if (uri.query.contains(QStringLiteral("service"))) g.service_uuid = uuidText(uri, QStringLiteral("service")).toStdString();
  if (uri.query.contains(QStringLiteral("type"))) {
    const QString t = uri.query.value(QStringLiteral("type")).toLower();
    if (t == QLatin1String("float32")) g.type = GattValueType::Float32;
    else if (t == QLatin1String("int16")) g.type = GattValueType::Int16;
    else if (t == QLatin1String("uint16")) g.type = GattValueType::Uint16;
    else if (t == QLatin1String("int32")) g.type = GattValueType::Int32;
    else throw Bad{tr("'type=%1': use float32, int16, uint16 or int32.").arg(t)};
  }
  if (uri.query.contains(QStringLiteral("count")))
    g.count = static_cast<int>(number(uri, QStringLiteral("count"), 1, GattValuesOptions::kMaxValues));
  if (uri.query.contains(QStringLiteral("mag"))) g.mag_index = indices(uri, QStringLiteral("mag"));
  if (uri.query.contains(QStringLiteral("unit"))) {
    const QByteArray u = uri.query.value(QStringLiteral("unit")).toUtf8();
    const auto unit = mag_unit_from_key(std::string_view(u.constData(), static_cast<std::size_t>(u.size())));
    if (!unit) throw Bad{tr("'unit=%1' is not a magnetometer unit (ut, nt, gauss, mg, counts).").arg(QString::fromUtf8(u))};
    g.mag_scale.unit = *unit;
  }
  if (uri.query.contains(QStringLiteral("counts_per_ut")))
    g.mag_scale.counts_per_ut = number(uri, QStringLiteral("counts_per_ut"), 1e-9, 1e9);
  if (uri.query.contains(QStringLiteral("accel"))) g.accel_index = indices(uri, QStringLiteral("accel"));
  if (uri.query.contains(QStringLiteral("accel_unit"))) {
    const QString a = uri.query.value(QStringLiteral("accel_unit"));
    if (a == QLatin1String("g")) g.accel_to_ms2 = kStandardGravity;
    else if (a != QLatin1String("ms2")) throw Bad{tr("'accel_unit=%1': use g or ms2.").arg(a)};
  }
  return g;
}

std::unique_ptr<SampleSource> lowEnergy(const SourceUri& uri) {
  BleOptions o;
  o.address = uri.target;
  QStringList known{QStringLiteral("profile"), QStringLiteral("random"), QStringLiteral("timeout"),
                    QStringLiteral("reconnect")};
  const QString profile = uri.profile.isEmpty() ? QStringLiteral("thingy52") : uri.profile.toLower();
  if (profile == QLatin1String("thingy52") || profile == QLatin1String("thingy")) {
    o.profile = BleProfile::Thingy52;
    known << QStringLiteral("rate");
    if (uri.query.contains(QStringLiteral("rate")))
      o.thingyMotionHz = static_cast<int>(std::lround(number(uri, QStringLiteral("rate"), 1, 200)));
  } else if (profile == QLatin1String("nus") || profile == QLatin1String("uart")) {
    o.profile = BleProfile::NordicUart;
    QStringList items;
    for (const QString& k : protocolKeys())
      if (uri.query.contains(k))
        items << k + QLatin1Char('=') + QString::fromUtf8(QUrl::toPercentEncoding(uri.query.value(k)));
    QString why;
    const auto lines = parseSourceUri(QStringLiteral("bt:%1?%2").arg(uri.target, items.join(QLatin1Char('&'))), &why);
    if (!lines) throw Bad{why};
    if (lines->protocol && !is_line_protocol(lines->protocol->kind))
      throw Bad{tr("The Nordic UART Service carries text lines: use a line protocol (motioncal, vectornav, xyz, "
                   "numeric) or auto.")};
    o.lineProtocol = lines->protocol;
    known << protocolKeys();
  } else if (profile == QLatin1String("sciencejournal")) {
    o.profile = BleProfile::GattValues;
    o.gatt = science_journal_magnetometer_options();
  } else if (profile == QLatin1String("gatt")) {
    o.profile = BleProfile::GattValues;
    o.gatt = gattOptions(uri);
    known << QStringLiteral("char") << QStringLiteral("service") << QStringLiteral("type") << QStringLiteral("count")
          << QStringLiteral("mag") << QStringLiteral("unit") << QStringLiteral("counts_per_ut")
          << QStringLiteral("accel") << QStringLiteral("accel_unit");
  } else {
    throw Bad{tr("Unknown BLE profile '%1' (thingy52, nus, sciencejournal, gatt).").arg(uri.profile)};
  }
  rejectUnknown(uri, known, QStringLiteral("ble"));
  if (uri.query.contains(QStringLiteral("random"))) {
    const QString r = uri.query.value(QStringLiteral("random"));
    if (r != QLatin1String("0") && r != QLatin1String("1")) throw Bad{tr("'random=%1': use 1 or 0.").arg(r)};
    o.randomAddress = r == QLatin1String("1");
  }
  commonKeys(uri, o.connectTimeoutMs, o.maxReconnectAttempts);
  return std::make_unique<BleSource>(o);
}

}  // namespace

std::unique_ptr<SampleSource> makeBluetoothSource(const SourceUri& uri, QString* error) {
  try {
    if (QBluetoothAddress(uri.target).isNull())
      throw Bad{tr("'%1' is not a Bluetooth address (expected AA:BB:CC:DD:EE:FF).").arg(uri.target)};
    if (uri.kind == SourceUri::Kind::BluetoothClassic) return classic(uri);
    if (uri.kind == SourceUri::Kind::BluetoothLe) return lowEnergy(uri);
    throw Bad{tr("'%1' is not a Bluetooth source.").arg(uri.text)};
  } catch (const Bad& b) {
    if (error) *error = b.message;
  } catch (const std::invalid_argument& e) {  // options a parser constructor rejected
    if (error) *error = tr("Protocol options rejected: %1").arg(QString::fromUtf8(e.what()));
  }
  return nullptr;
}

}  // namespace lodestone::sensors
