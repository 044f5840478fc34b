// A user-facing message from the core, kept as a key and its arguments so that the Qt layers can
// translate it (the core has no Qt and no translator). The key is the English text with Qt-style
// %1..%9 placeholders; it is a string literal marked with LODESTONE_TR_NOOP, which lupdate reads as
// QT_TRANSLATE_NOOP (translations/CMakeLists.txt sets the alias), so the key lands in the .ts files.
// Numbers stay numbers until display, so each layer formats them in its own locale: the CLI and
// JSON in the C locale, the GUI in the surveyor's.
#pragma once

#include <string>
#include <vector>

// Marks `text` for translation in `context` and evaluates to `text` (a const char*).
#define LODESTONE_TR_NOOP(context, text) text

namespace lodestone {

// The translation context of every core message (models/core_text.h translates in it).
inline constexpr const char* kCoreMessageContext = "lodestone::core";

struct MessageArg {
  std::string text;       // used when decimals < 0
  double number = 0.0;
  int decimals = -1;      // >= 0: a number shown with this many decimals
  bool show_sign = false; // "+1.5" as printf's %+
};

struct Message {
  const char* key = "";   // English template with %1..%9, from LODESTONE_TR_NOOP
  std::vector<MessageArg> args;

  Message() = default;
  explicit Message(const char* k) : key(k) {}
  Message& arg(const std::string& s);
  Message& arg(const char* s) { return arg(std::string(s)); }
  Message& arg(char c) { return arg(std::string(1, c)); }
  Message& arg(double v, int decimals, bool show_sign = false);
  Message& arg(int v) { return arg(static_cast<double>(v), 0); }
  Message& arg(std::size_t v) { return arg(static_cast<double>(v), 0); }

  // The English text with the arguments in the C locale (what the CLI and JSON print).
  std::string text() const;
};

// Substitutes %1..%9 of `templ` with `args` (already formatted); %% and unknown markers stay.
std::string substitute(const std::string& templ, const std::vector<std::string>& args);

}  // namespace lodestone
