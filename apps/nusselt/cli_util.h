// Shared command-line conventions: errors are one line on stderr and exit code 2.
#pragma once
#include <array>
#include <cstdio>
#include <stdexcept>
#include <string>

#include <CLI/CLI.hpp>

#include "common/array_io.h"

namespace nusselt::cli {

constexpr int kUsageError = 2;

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Runs app.parse(argc, argv) and then body(); --help prints and returns 0; any parse or
// usage error or unwritable output prints "nusselt <cmd>: error: ..." and returns 2.
template <class Body>
int run(CLI::App& app, int argc, char** argv, Body body) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    std::fputs(app.help().c_str(), stdout);
    return 0;
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "nusselt %s: error: %s\n", app.get_name().c_str(), e.what());
    return kUsageError;
  }
  try {
    return body();
  } catch (const UsageError& e) {
    std::fprintf(stderr, "nusselt %s: error: %s\n", app.get_name().c_str(), e.what());
    return kUsageError;
  } catch (const IoError& e) { // an output path that cannot be written: the user's to fix
    std::fprintf(stderr, "nusselt %s: error: %s\n", app.get_name().c_str(), e.what());
    return kUsageError;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "nusselt %s: error: %s\n", app.get_name().c_str(), e.what());
    return 1;
  }
}

// "x,y,z" (or with spaces) -> three finite doubles; `what` names the option in errors.
std::array<double, 3> parse_triple(const std::string& text, const char* what);
// "a,b,c,d" -> four finite doubles.
std::array<double, 4> parse_quad(const std::string& text, const char* what);

} // namespace nusselt::cli
