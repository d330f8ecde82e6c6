// One entry point per `nusselt <command>`; argv[0] is the command name.
#pragma once

int cmd_sample(int argc, char** argv);
int cmd_cap(int argc, char** argv);
int cmd_render(int argc, char** argv);
int cmd_report(int argc, char** argv);
int cmd_plot_map(int argc, char** argv);
int cmd_selftest(int argc, char** argv);
int cmd_make_scene(int argc, char** argv);
