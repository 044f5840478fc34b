// Message formatting in the C locale; see message.h.
#include "text/message.h"

#include <cstdio>

namespace lodestone {

Message& Message::arg(const std::string& s) {
  MessageArg a;
  a.text = s;
  args.push_back(std::move(a));
  return *this;
}

Message& Message::arg(double v, int decimals, bool show_sign) {
  MessageArg a;
  a.number = v;
  a.decimals = decimals < 0 ? 0 : decimals;
  a.show_sign = show_sign;
  args.push_back(std::move(a));
  return *this;
}

namespace {
std::string c_locale(const MessageArg& a) {
  if (a.decimals < 0) return a.text;
  char buf[64];
  std::snprintf(buf, sizeof buf, a.show_sign ? "%+.*f" : "%.*f", a.decimals, a.number);
  return buf;
}
}  // namespace

std::string Message::text() const {
  std::vector<std::string> shown;
  shown.reserve(args.size());
  for (const MessageArg& a : args) shown.push_back(c_locale(a));
  return substitute(key ? key : "", shown);
}

std::string substitute(const std::string& templ, const std::vector<std::string>& args) {
  std::string out;
  out.reserve(templ.size() + 16);
  for (std::size_t i = 0; i < templ.size(); ++i) {
    const char c = templ[i];
    if (c == '%' && i + 1 < templ.size() && templ[i + 1] >= '1' && templ[i + 1] <= '9') {
      const std::size_t k = static_cast<std::size_t>(templ[i + 1] - '1');
      if (k < args.size()) {
        out += args[k];
        ++i;
        continue;
      }
    }
    out += c;
  }
  return out;
}

}  // namespace lodestone
