// lodestone-cli: dispatches to one verb per file. Errors from the core and io layers end as one
// clear line on stderr with exit code 1; usage errors print the verb's usage with exit code 2.
#include <QLocale>
#include <algorithm>
#include <cstdio>
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "heatmap_png.h"
#include "io/io_error.h"
#include "verbs.h"

namespace lodestone::cli {

namespace {
std::vector<Verb>& registry() {
  static std::vector<Verb> verbs;  // function-local: safe to use from other files' static initialisers
  return verbs;
}
}  // namespace

bool register_verb(Verb verb) {
  auto& verbs = registry();
  verbs.push_back(std::move(verb));
  std::stable_sort(verbs.begin(), verbs.end(), [](const Verb& a, const Verb& b) {
    return a.order != b.order ? a.order < b.order : a.spec.name < b.spec.name;
  });
  return true;
}

const std::vector<Verb>& all_verbs() { return registry(); }

namespace {
void print_overview(std::ostream& out) {
  out << "usage: lodestone-cli VERB [arguments] [options]\n\n"
         "Lodestone " LODESTONE_VERSION " - geomagnetic indoor surveying, localization and SLAM.\n\nverbs:\n";
  for (const auto& v : all_verbs()) {
    out << "  " << v.spec.name << std::string(v.spec.name.size() < 12 ? 12 - v.spec.name.size() : 1, ' ')
        << v.spec.summary << "\n";
  }
  out << "\n'lodestone-cli VERB --help' describes a verb. Units: microtesla, metres, seconds.\n";
}
}  // namespace

}  // namespace lodestone::cli

int main(int argc, char** argv) {
  using namespace lodestone::cli;
  // Qt's GUI application, if a verb made one, goes before static destruction on every return.
  struct GuiShutdown {
    ~GuiShutdown() { shutdown_gui_application(); }
  } gui_shutdown;
  // Output is a machine contract (JSON, CSV, PDFs checked against them): numbers in the C locale
  // whatever the surveyor's LANG, also where the shared report code formats them with QLocale().
  QLocale::setDefault(QLocale::c());
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty() || args[0] == "-h" || args[0] == "--help" || args[0] == "help") {
    print_overview(std::cout);
    return args.empty() ? 2 : 0;
  }
  if (args[0] == "--version") {
    std::cout << "lodestone-cli " LODESTONE_VERSION "\n";
    return 0;
  }
  for (const auto& verb : all_verbs()) {
    if (verb.spec.name != args[0]) continue;
    const std::vector<std::string> rest(args.begin() + 1, args.end());
    try {
      const Args parsed(verb.spec, rest);
      if (parsed.help()) {
        std::cout << usage_text(verb.spec);
        return 0;
      }
      return verb.run(parsed);
    } catch (const UsageError& e) {
      std::cerr << "lodestone-cli " << verb.spec.name << ": " << e.what() << "\n\n" << usage_text(verb.spec);
      return 2;
    } catch (const lodestone::IoError& e) {
      std::cerr << "lodestone-cli " << verb.spec.name << ": " << e.what() << "\n";
      return 1;
    } catch (const std::exception& e) {
      std::cerr << "lodestone-cli " << verb.spec.name << ": " << e.what() << "\n";
      return 1;
    }
  }
  std::cerr << "lodestone-cli: unknown verb '" << args[0] << "'\n\n";
  print_overview(std::cerr);
  return 2;
}
