// Source URI parsing: scheme, target, then key=value options checked against what each scheme
// understands, so a typo ("baud=11520O", "protcol=") is an error rather than a silent default.
#include "source_uri.h"

#include <array>
#include <cmath>

#include <QCoreApplication>
#include <QStringList>
#include <QUrl>

#include "bluetooth_uri.h"
#include "protocols/mag_scale.h"
#include "replay_source.h"
#include "serial_source.h"

namespace lodestone::sensors {

namespace {

// Thrown inside the parser and turned into the error text at the boundary.
struct UriError {
  QString message;
};

QString tr(const char* text) { return QCoreApplication::translate("lodestone::sensors", text); }

double number(const QString& key, const QString& value) {
  bool ok = false;
  const double v = value.toDouble(&ok);
  if (!ok || !std::isfinite(v)) throw UriError{tr("'%1=%2' is not a number.").arg(key, value)};
  return v;
}

std::array<int, 3> columns(const QString& key, const QString& value) {
  const QStringList parts = value.split(QLatin1Char(','));
  std::array<int, 3> c{};
  bool ok = parts.size() == 3;
  for (int i = 0; ok && i < 3; ++i) {
    c[static_cast<std::size_t>(i)] = parts[i].trimmed().toInt(&ok);
    ok = ok && c[static_cast<std::size_t>(i)] >= 0 && c[static_cast<std::size_t>(i)] < NumericLineParser::kMaxColumns;
  }
  if (!ok)
    throw UriError{tr("'%1=%2' needs three column numbers from 0 to %3, like %1=0,1,2.")
                       .arg(key, value)
                       .arg(NumericLineParser::kMaxColumns - 1)};
  return c;
}

MagUnit unit(const QString& value) {
  const QByteArray u = value.toUtf8();
  const auto m = mag_unit_from_key(std::string_view(u.constData(), static_cast<std::size_t>(u.size())));
  if (!m) throw UriError{tr("'unit=%1' is not a magnetometer unit (ut, nt, gauss, mg, counts).").arg(value)};
  return *m;
}

// The protocol keys of serial and bt URIs; unknown keys are left for the caller to reject.
std::optional<ProtocolOptions> protocol_options(const QMap<QString, QString>& q, QStringList& used) {
  const QString key = q.value(QStringLiteral("protocol"), QStringLiteral("auto"));
  used << QStringLiteral("protocol");
  std::optional<ProtocolOptions> o;
  if (key.compare(QLatin1String("auto"), Qt::CaseInsensitive) != 0) {
    const QByteArray k = key.toUtf8();
    const auto kind = protocol_kind_from_key(std::string_view(k.constData(), static_cast<std::size_t>(k.size())));
    if (!kind)
      throw UriError{tr("Unknown protocol '%1' (motioncal, vectornav, xyz, numeric, shimmer3, or auto).").arg(key)};
    o = ProtocolOptions{};
    o->kind = *kind;
  }
  const auto need = [&](const char* name, std::initializer_list<ProtocolKind> kinds) {
    used << QString::fromLatin1(name);
    if (!q.contains(QString::fromLatin1(name))) return false;
    bool fits = false;
    for (ProtocolKind k : kinds) fits = fits || (o && o->kind == k);
    if (!fits) {
      QStringList names;
      for (ProtocolKind k : kinds) names << QString::fromLatin1(protocol_kind_key(k).data());
      throw UriError{tr("'%1' applies only with protocol=%2.").arg(QString::fromLatin1(name), names.join(QLatin1Char('|')))};
    }
    return true;
  };
  const auto val = [&](const char* name) { return q.value(QString::fromLatin1(name)); };
  if (need("columns", {ProtocolKind::NumericLines})) o->numeric.mag_columns = columns(QStringLiteral("columns"), val("columns"));
  if (need("accel_columns", {ProtocolKind::NumericLines}))
    o->numeric.accel_columns = columns(QStringLiteral("accel_columns"), val("accel_columns"));
  if (need("unit", {ProtocolKind::NumericLines, ProtocolKind::LabelledXyz})) {
    if (o->kind == ProtocolKind::NumericLines) o->numeric.mag_scale.unit = unit(val("unit"));
    else o->labelled.unitless.unit = unit(val("unit"));
  }
  if (need("counts_per_ut", {ProtocolKind::NumericLines, ProtocolKind::LabelledXyz})) {
    const double c = number(QStringLiteral("counts_per_ut"), val("counts_per_ut"));
    if (!(c > 0)) throw UriError{tr("'counts_per_ut' must be positive.")};
    o->numeric.mag_scale.counts_per_ut = c;
    o->labelled.unitless.counts_per_ut = c;
  }
  if (need("sep", {ProtocolKind::NumericLines})) {
    static const QMap<QString, FieldSeparator> seps{{QStringLiteral("auto"), FieldSeparator::Auto},
                                                    {QStringLiteral("comma"), FieldSeparator::Comma},
                                                    {QStringLiteral("semicolon"), FieldSeparator::Semicolon},
                                                    {QStringLiteral("tab"), FieldSeparator::Tab},
                                                    {QStringLiteral("space"), FieldSeparator::Whitespace}};
    if (!seps.contains(val("sep"))) throw UriError{tr("'sep=%1': use auto, comma, semicolon, tab or space.").arg(val("sep"))};
    o->numeric.separator = seps.value(val("sep"));
  }
  if (need("lines", {ProtocolKind::MotionCal})) {
    const QString l = val("lines");
    if (l == QLatin1String("raw")) o->motioncal.sample_lines = MotionCalSampleLines::RawOnly;
    else if (l == QLatin1String("uni")) o->motioncal.sample_lines = MotionCalSampleLines::UniOnly;
    else if (l == QLatin1String("auto")) o->motioncal.sample_lines = MotionCalSampleLines::Auto;
    else throw UriError{tr("'lines=%1': use raw, uni or auto.").arg(l)};
  }
  if (need("checksum", {ProtocolKind::VectorNav})) {
    const QString c = val("checksum");
    if (c != QLatin1String("required") && c != QLatin1String("optional"))
      throw UriError{tr("'checksum=%1': use required or optional.").arg(c)};
    o->vectornav.require_checksum = c == QLatin1String("required");
  }
  return o;
}

void reject_unknown(const QMap<QString, QString>& q, const QStringList& used, const QString& scheme) {
  for (auto it = q.cbegin(); it != q.cend(); ++it)
    if (!used.contains(it.key()))
      throw UriError{tr("Unknown option '%1' for a %2: source (known: %3).").arg(it.key(), scheme, used.join(QStringLiteral(", ")))};
}

SourceUri parse(const QString& text) {
  SourceUri u;
  u.text = text.trimmed();
  const qsizetype colon = u.text.indexOf(QLatin1Char(':'));
  if (colon <= 0)
    throw UriError{tr("'%1' is not a source URI: it needs a scheme (serial:, bt:, ble:, replay:, sim:).").arg(u.text)};
  const QString scheme = u.text.left(colon).toLower();
  QString rest = u.text.mid(colon + 1);
  const qsizetype qmark = rest.indexOf(QLatin1Char('?'));
  const QString query = qmark >= 0 ? rest.mid(qmark + 1) : QString();
  u.target = QUrl::fromPercentEncoding(rest.left(qmark >= 0 ? qmark : rest.size()).toUtf8());
  for (const QString& item : query.split(QLatin1Char('&'), Qt::SkipEmptyParts)) {
    const qsizetype eq = item.indexOf(QLatin1Char('='));
    if (eq <= 0) throw UriError{tr("Option '%1' needs the form key=value.").arg(item)};
    const QString key = item.left(eq).toLower();
    if (u.query.contains(key)) throw UriError{tr("Option '%1' is given twice.").arg(key)};
    u.query.insert(key, QUrl::fromPercentEncoding(item.mid(eq + 1).toUtf8()));
  }
  QStringList used;
  if (scheme == QLatin1String("serial")) {
    u.kind = SourceUri::Kind::Serial;
    if (u.target.isEmpty()) throw UriError{tr("A serial: source needs a device path, like serial:/dev/ttyUSB0.")};
    used << QStringLiteral("baud");
    if (u.query.contains(QStringLiteral("baud"))) {
      bool ok = false;
      u.baud = u.query.value(QStringLiteral("baud")).toInt(&ok);
      if (!ok || u.baud <= 0) throw UriError{tr("'baud=%1' is not a baud rate.").arg(u.query.value(QStringLiteral("baud")))};
    }
    u.protocol = protocol_options(u.query, used);
  } else if (scheme == QLatin1String("bt")) {
    u.kind = SourceUri::Kind::BluetoothClassic;
    if (u.target.isEmpty()) throw UriError{tr("A bt: source needs a device address, like bt:00:11:22:33:44:55.")};
    u.protocol = protocol_options(u.query, used);
    return u;  // further keys are checked by the Bluetooth source
  } else if (scheme == QLatin1String("ble")) {
    u.kind = SourceUri::Kind::BluetoothLe;
    if (u.target.isEmpty()) throw UriError{tr("A ble: source needs a device address, like ble:C0:11:22:33:44:55.")};
    u.profile = u.query.value(QStringLiteral("profile"));
    return u;  // further keys are checked by the Bluetooth source
  } else if (scheme == QLatin1String("replay")) {
    u.kind = SourceUri::Kind::Replay;
    if (u.target.isEmpty()) throw UriError{tr("A replay: source needs a file, like replay:walk.csv.")};
    used << QStringLiteral("speed");
    if (u.query.contains(QStringLiteral("speed"))) {
      u.speed = number(QStringLiteral("speed"), u.query.value(QStringLiteral("speed")));
      if (u.speed < 0) throw UriError{tr("'speed' must be 0 (as fast as possible) or positive.")};
    }
  } else if (scheme == QLatin1String("sim")) {
    u.kind = SourceUri::Kind::Simulator;
    if (u.target != QLatin1String("demo")) throw UriError{tr("The simulator knows one site: use sim:demo.")};
    used << QStringLiteral("rate") << QStringLiteral("noise") << QStringLiteral("offset") << QStringLiteral("seed");
    const auto val = [&](const char* k) { return u.query.value(QString::fromLatin1(k)); };
    if (u.query.contains(QStringLiteral("rate"))) {
      u.sim.rate_hz = number(QStringLiteral("rate"), val("rate"));
      if (!(u.sim.rate_hz > 0 && u.sim.rate_hz <= 1000)) throw UriError{tr("'rate' must be in (0, 1000] Hz.")};
    }
    if (u.query.contains(QStringLiteral("noise"))) {
      u.sim.noise_ut = number(QStringLiteral("noise"), val("noise"));
      if (u.sim.noise_ut < 0) throw UriError{tr("'noise' must not be negative.")};
    }
    if (u.query.contains(QStringLiteral("seed"))) {
      const double s = number(QStringLiteral("seed"), val("seed"));
      if (s < 0 || s != std::floor(s)) throw UriError{tr("'seed' must be a whole number.")};
      u.sim.noise_seed = static_cast<std::uint64_t>(s);
    }
    if (u.query.contains(QStringLiteral("offset"))) {
      const QStringList p = val("offset").split(QLatin1Char(','));
      if (p.size() != 3) throw UriError{tr("'offset' needs three values in uT, like offset=10,-5,3.")};
      for (int i = 0; i < 3; ++i) u.sim.hard_iron_ut[i] = number(QStringLiteral("offset"), p[i]);
    }
  } else {
    throw UriError{tr("Unknown source scheme '%1:' (serial:, bt:, ble:, replay:, sim:).").arg(scheme)};
  }
  reject_unknown(u.query, used, scheme);
  return u;
}

}  // namespace

std::optional<SourceUri> parseSourceUri(const QString& text, QString* error) {
  try {
    return parse(text);
  } catch (const UriError& e) {
    if (error) *error = e.message;
    return std::nullopt;
  }
}

QString protocolKey(const std::optional<ProtocolOptions>& protocol) {
  if (!protocol) return QStringLiteral("auto");
  return QString::fromLatin1(protocol_kind_key(protocol->kind).data());
}

std::unique_ptr<SampleSource> makeSource(const SourceUri& uri, QString* error) {
  QString message;
  std::unique_ptr<SampleSource> source;
  switch (uri.kind) {
    case SourceUri::Kind::Serial: {
      auto s = std::make_unique<SerialSource>(uri.target, uri.baud);
      try {
        s->setProtocol(uri.protocol);
      } catch (const std::exception& e) {
        message = tr("Protocol options rejected: %1").arg(QString::fromUtf8(e.what()));
        break;
      }
      source = std::move(s);
      break;
    }
    case SourceUri::Kind::Replay: {
      auto r = ReplaySource::fromFile(uri.target, &message);
      if (r) r->setSpeed(uri.speed);
      source = std::move(r);
      break;
    }
    case SourceUri::Kind::Simulator: source = std::make_unique<SimulatedSource>(uri.sim); break;
    // ---- Bluetooth: options and sources in bluetooth_uri.cpp. ----
    case SourceUri::Kind::BluetoothClassic:
    case SourceUri::Kind::BluetoothLe: source = makeBluetoothSource(uri, &message); break;
    // ---- end of the Bluetooth branch ----
  }
  if (!source && error) *error = message;
  return source;
}

}  // namespace lodestone::sensors
