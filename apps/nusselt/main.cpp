// `nusselt <command> ...`: CLI11 subcommands, one command per file. Each subcommand hands
// its arguments unparsed to the command (prefix_command), which parses them with its own
// CLI::App (options, help, errors: cli_util.h), so `nusselt <command> --help` is the
// command's help and every error names the command.
#include <cstdio>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include <nusselt/config.h>

#include "cli_util.h"
#include "commands.h"

namespace {

struct Command {
  const char* name;
  int (*run)(int, char**);
  const char* summary;
};

constexpr Command kCommands[] = {
    {"report", cmd_report, "render the comparison report (the main job)"},
    {"render", cmd_render, "render a scene (Mitsuba 3 XML subset) with a light-sampling strategy"},
    {"sample", cmd_sample, "dump samples of a projected cap (CSV or .npy)"},
    {"cap", cmd_cap, "print the geometry of a projected cap as JSON"},
    {"plot-map", cmd_plot_map, "draw the parallel or radial map of a configuration"},
    {"selftest", cmd_selftest, "adversarial sweep of every configuration boundary"},
    {"make-scene", cmd_make_scene, "write a generated scene (many lights) as Mitsuba 3 XML"},
};

std::string version() {
  return "nusselt " + std::to_string(NUSSELT_VERSION_MAJOR) + "." +
         std::to_string(NUSSELT_VERSION_MINOR) + "." + std::to_string(NUSSELT_VERSION_PATCH);
}

// The top-level help: the version, the usage line and the commands.
class Formatter : public CLI::Formatter {
public:
  std::string make_help(const CLI::App* app, std::string, CLI::AppFormatMode) const override {
    std::string s =
        version() + " - sampling spherical lights by projected solid angle\n\n" +
        "usage: nusselt <command> [options]   (nusselt <command> --help for details)\n" +
        "       nusselt --help | --version\n\ncommands:\n";
    char line[160];
    for (const CLI::App* sub :
         app->get_subcommands([](const CLI::App* a) { return !a->get_group().empty(); })) {
      std::snprintf(line, sizeof line, "  %-10s %s\n", sub->get_name().c_str(),
                    sub->get_description().c_str());
      s += line;
    }
    return s;
  }
};

} // namespace

int main(int argc, char** argv) {
  CLI::App app("sampling spherical lights by projected solid angle", "nusselt");
  app.formatter(std::make_shared<Formatter>());
  app.set_version_flag("--version", version());
  app.require_subcommand(0, 1);
  const Command* chosen = nullptr;
  for (const Command& c : kCommands) {
    CLI::App* sub = app.add_subcommand(c.name, c.summary);
    sub->prefix_command(); // everything after the name goes to the command
    sub->set_help_flag();  // including --help
    sub->callback([&chosen, &c] { chosen = &c; });
  }
  app.add_subcommand("help", "")->group(""); // `nusselt help`, as --help
  // app.help() would describe the parsed subcommand: format the top level directly.
  const auto usage = [&app] {
    return app.get_formatter()->make_help(&app, "", CLI::AppFormatMode::Normal);
  };
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    std::fputs(usage().c_str(), stdout);
    return 0;
  } catch (const CLI::CallForVersion&) {
    std::printf("%s\n", version().c_str());
    return 0;
  } catch (const CLI::ExtrasError& e) {
    // An unknown first word: name it (the other words are the command's business).
    const std::vector<std::string> extra = app.remaining();
    const std::string what = extra.empty() ? std::string(e.what()) : extra.front();
    std::fprintf(stderr, "nusselt: error: unknown %s '%s' (try nusselt --help)\n",
                 what.rfind('-', 0) == 0 ? "option" : "command", what.c_str());
    return nusselt::cli::kUsageError;
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "nusselt: error: %s (try nusselt --help)\n", e.what());
    return nusselt::cli::kUsageError;
  }
  if (app.got_subcommand("help")) {
    std::fputs(usage().c_str(), stdout);
    return 0;
  }
  if (!chosen) {
    std::fputs(usage().c_str(), stderr);
    return nusselt::cli::kUsageError;
  }
  // The command parses its own arguments: argv[0] is its name.
  std::vector<std::string> args = app.get_subcommand(chosen->name)->remaining();
  std::vector<char*> av;
  av.push_back(const_cast<char*>(chosen->name));
  for (std::string& a : args) av.push_back(a.data());
  av.push_back(nullptr);
  return chosen->run(int(av.size()) - 1, av.data());
}
