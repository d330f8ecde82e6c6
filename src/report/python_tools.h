// Running the plotting script (tools/nusselt_plots.py, embedded in the binary at build
// time) with Debian's /usr/bin/python3 and matplotlib.
#pragma once
#include <stdexcept>
#include <string>
#include <vector>

namespace nusselt::report {

struct PlotError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The interpreter: $NUSSELT_PYTHON if set, else /usr/bin/python3 (Debian's, with
// python3-matplotlib), else python3 on PATH. Throws PlotError with install advice when
// none can be found.
std::string python_interpreter();

// Throws PlotError (one line, with the fix) unless the interpreter imports matplotlib
// and numpy.
void check_plotting();

// Runs `python - <args...>` with the embedded script on stdin (or the file
// $NUSSELT_TOOLS_DIR/nusselt_plots.py when that variable is set, for development).
// Throws PlotError when it fails.
// cwd: the working folder of the script (empty: the current one).
void run_plot_script(const std::vector<std::string>& args, const std::string& cwd = "");

// The embedded script's text (written into the report folder for re-plotting).
const std::string& plot_script_source();

} // namespace nusselt::report
