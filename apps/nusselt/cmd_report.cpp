// Placeholder until the command lands.
#include <cstdio>

#include "commands.h"

int cmd_report(int, char**) {
  std::fprintf(stderr, "nusselt: this command is not built yet\n");
  return 1;
}
