// See core_text.h.
#include "core_text.h"

#include <QCoreApplication>
#include <QLocale>

namespace lodestone::models {

QString translated(const lodestone::Message& message) {
  QString text = QCoreApplication::translate(lodestone::kCoreMessageContext, message.key);
  const QLocale locale;
  for (int i = 0; i < static_cast<int>(message.args.size()) && i < 9; ++i) {
    const lodestone::MessageArg& a = message.args[static_cast<std::size_t>(i)];
    QString value;
    if (a.decimals < 0) {
      value = QString::fromStdString(a.text);
    } else {
      value = locale.toString(a.number, 'f', a.decimals);
      if (a.show_sign && a.number >= 0.0) value.prepend(locale.positiveSign());
    }
    // Each %N by number (not QString::arg's lowest-first rule), so a translation may reorder them.
    text.replace(QLatin1Char('%') + QString::number(i + 1), value);
  }
  return text;
}

QString translatedKey(const std::string& english) {
  return QCoreApplication::translate(lodestone::kCoreMessageContext, english.c_str());
}

QString describeIoError(const lodestone::IoError& error) {
  using Kind = lodestone::IoError::Kind;
  QString what;
  switch (error.kind()) {
    case Kind::NotFound:
      what = QCoreApplication::translate("lodestone::models::IoError", "The file was not found.");
      break;
    case Kind::NotLodestone:
      what = QCoreApplication::translate("lodestone::models::IoError", "This is not a Lodestone file.");
      break;
    case Kind::NewerVersion:
      what = QCoreApplication::translate("lodestone::models::IoError",
                                         "The file was written by a newer Lodestone; update Lodestone to open it.");
      break;
    case Kind::Corrupt:
      what = QCoreApplication::translate("lodestone::models::IoError", "The file is damaged; it was left as it is.");
      break;
    case Kind::BadFormat:
      what = QCoreApplication::translate("lodestone::models::IoError",
                                         "The file's content is not in the expected format.");
      break;
    case Kind::Write:
      what = QCoreApplication::translate("lodestone::models::IoError", "The file could not be written.");
      break;
  }
  return what + QLatin1Char('\n') + QString::fromStdString(error.what());
}

QStringList translated(const std::vector<lodestone::Message>& messages) {
  QStringList out;
  for (const lodestone::Message& m : messages) out << translated(m);
  return out;
}

}  // namespace lodestone::models
