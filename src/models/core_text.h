// Translation of the core's keyed messages (core/text/message.h): the key is looked up in the
// "lodestone::core" context, then the arguments are put in, numbers formatted in the default
// QLocale (the surveyor's language, set by app/language). Untranslated keys read as English.
#pragma once

#include <QString>
#include <QStringList>
#include <string>
#include <vector>

#include "io/io_error.h"
#include "text/message.h"

namespace lodestone::models {

QString translated(const lodestone::Message& message);
// A fixed core string that is its own key (marked LODESTONE_TR_NOOP in the core).
QString translatedKey(const std::string& english);
// A file error for the surveyor: a translated sentence for its kind, then the core's detail
// (which names the file and the line, in English).
QString describeIoError(const lodestone::IoError& error);
QStringList translated(const std::vector<lodestone::Message>& messages);

}  // namespace lodestone::models
