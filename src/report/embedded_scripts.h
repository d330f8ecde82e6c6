// The plotting script, tools/nusselt_plots.py, compiled into the library (generated file
// embedded_scripts.cpp) so that an installed binary needs no source tree.
#pragma once

namespace nusselt::report {
const char* embedded_plot_script();
}
