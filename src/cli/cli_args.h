// Command-line parsing for lodestone-cli verbs: each verb declares its options (for --help and
// to reject unknown ones), then reads positionals and option values with typed accessors.
#pragma once

#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace lodestone::cli {

// A usage error: printed with the verb's usage line, exit code 2.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct OptionSpec {
  std::string name;       // without dashes, e.g. "components"
  std::string value_name; // empty for a flag
  std::string help;
};

struct VerbSpec {
  std::string name;
  std::string synopsis;   // "PROJECT [options]"
  std::string summary;    // one line
  std::vector<OptionSpec> options;
  int min_positionals = 0;
  int max_positionals = 0;  // -1: any number
};

class Args {
 public:
  // Throws UsageError for unknown options, missing values or a wrong number of positionals.
  Args(const VerbSpec& spec, const std::vector<std::string>& argv);
  bool help() const { return help_; }
  bool flag(const std::string& name) const { return values_.count(name) > 0; }
  std::optional<std::string> get(const std::string& name) const;
  std::string get_or(const std::string& name, const std::string& fallback) const;
  double number(const std::string& name, double fallback) const;  // UsageError when not a number
  const std::vector<std::string>& positionals() const { return positionals_; }

 private:
  std::map<std::string, std::string> values_;
  std::vector<std::string> positionals_;
  bool help_ = false;
};

std::string usage_text(const VerbSpec& spec);

// "A:B" as two numbers (--range LO:HI, --db-span A:B); nullopt when it is not of that form. The
// caller checks what the numbers must satisfy and words the usage error.
std::optional<std::pair<double, double>> number_pair(const std::string& text);
// "A,B,C" as exactly `count` finite numbers (--georef LAT,LON,BEARING_DEG); nullopt otherwise.
std::optional<std::vector<double>> number_list(const std::string& text, std::size_t count);

}  // namespace lodestone::cli
