// Option parsing: --name value, --name=value, flags, -h/--help, and "--" to end options.
#include "cli_args.h"

#include <charconv>
#include <cmath>
#include <sstream>

namespace lodestone::cli {

namespace {
const OptionSpec* find_option(const VerbSpec& spec, const std::string& name) {
  for (const auto& o : spec.options)
    if (o.name == name) return &o;
  return nullptr;
}
}  // namespace

Args::Args(const VerbSpec& spec, const std::vector<std::string>& argv) {
  bool options_done = false;
  for (size_t i = 0; i < argv.size(); ++i) {
    const std::string& a = argv[i];
    if (!options_done && (a == "-h" || a == "--help")) {
      help_ = true;
      continue;
    }
    if (!options_done && a == "--") {
      options_done = true;
      continue;
    }
    if (!options_done && a.size() > 2 && a.rfind("--", 0) == 0) {
      std::string name = a.substr(2), value;
      bool has_value = false;
      if (auto eq = name.find('='); eq != std::string::npos) {
        value = name.substr(eq + 1);
        name = name.substr(0, eq);
        has_value = true;
      }
      const OptionSpec* o = find_option(spec, name);
      if (!o) throw UsageError("unknown option --" + name + " for '" + spec.name + "'");
      if (o->value_name.empty()) {
        if (has_value) throw UsageError("--" + name + " takes no value");
        values_[name] = "1";
        continue;
      }
      if (!has_value) {
        if (i + 1 >= argv.size()) throw UsageError("--" + name + " needs a value (" + o->value_name + ")");
        value = argv[++i];
      }
      values_[name] = value;
      continue;
    }
    if (!options_done && a.size() == 2 && a[0] == '-' && a[1] == 'o') {  // -o FILE, the common short form
      if (!find_option(spec, "output")) throw UsageError("unknown option -o for '" + spec.name + "'");
      if (i + 1 >= argv.size()) throw UsageError("-o needs a file name");
      values_["output"] = argv[++i];
      continue;
    }
    positionals_.push_back(a);
  }
  if (help_) return;
  const int n = static_cast<int>(positionals_.size());
  if (n < spec.min_positionals) throw UsageError("missing arguments for '" + spec.name + "'");
  if (spec.max_positionals >= 0 && n > spec.max_positionals)
    throw UsageError("too many arguments for '" + spec.name + "': " + positionals_.back());
}

std::optional<std::string> Args::get(const std::string& name) const {
  auto it = values_.find(name);
  if (it == values_.end()) return std::nullopt;
  return it->second;
}

std::string Args::get_or(const std::string& name, const std::string& fallback) const {
  return get(name).value_or(fallback);
}

double Args::number(const std::string& name, double fallback) const {
  const auto v = get(name);
  if (!v) return fallback;
  double d = 0;
  const auto [ptr, ec] = std::from_chars(v->data(), v->data() + v->size(), d);
  if (ec != std::errc() || ptr != v->data() + v->size() || !std::isfinite(d))
    throw UsageError("--" + name + " expects a number, got '" + *v + "'");
  return d;
}

std::optional<std::pair<double, double>> number_pair(const std::string& text) {
  const auto colon = text.find(':');
  double a = 0, b = 0;
  if (colon == std::string::npos || std::from_chars(text.data(), text.data() + colon, a).ec != std::errc() ||
      std::from_chars(text.data() + colon + 1, text.data() + text.size(), b).ec != std::errc())
    return std::nullopt;
  return std::make_pair(a, b);
}

std::optional<std::vector<double>> number_list(const std::string& text, std::size_t count) {
  std::vector<double> out;
  const char* p = text.data();
  const char* end = text.data() + text.size();
  while (true) {
    double v = 0;
    const auto [next, ec] = std::from_chars(p, end, v);
    if (ec != std::errc() || !std::isfinite(v)) return std::nullopt;
    out.push_back(v);
    if (next == end) break;
    if (*next != ',') return std::nullopt;
    p = next + 1;
  }
  if (out.size() != count) return std::nullopt;
  return out;
}

std::string usage_text(const VerbSpec& spec) {
  std::ostringstream s;
  s << "usage: lodestone-cli " << spec.name << ' ' << spec.synopsis << "\n\n" << spec.summary << "\n";
  if (!spec.options.empty()) s << "\noptions:\n";
  for (const auto& o : spec.options) {
    std::string left = "  --" + o.name + (o.value_name.empty() ? "" : " " + o.value_name);
    if (o.name == "output") left = "  -o, --output " + o.value_name;
    s << left;
    s << std::string(left.size() < 28 ? 28 - left.size() : 1, ' ') << o.help << "\n";
  }
  s << "  -h, --help" << std::string(18, ' ') << "show this help\n";
  return s.str();
}

}  // namespace lodestone::cli
