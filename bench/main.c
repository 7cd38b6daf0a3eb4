/* main.c -- `cdt3-bench`: subcommand dispatch. */
#include "bn_cli.h"
#include "bn_mesh.h"

#include <stdio.h>
#include <string.h>

static const char usage[] =
    "usage: cdt3-bench <command> [options]\n"
    "\n"
    "Times cdt3 against CGAL 5.5 and TetGen 1.5 in one run.\n"
    "\n"
    "commands:\n"
    "  dt --points N [--dist uniform|sphere|grid|clustered] [--vs cgal,tetgen]\n"
    "     [--repeat R] [--seed S] [--check] [--json FILE]\n"
    "        Delaunay tetrahedralization of N generated points\n"
    "  mesh --manifest FILE | --inputs FILES... [--algos new,classic] [--vs tetgen]\n"
    "     [--timeout S] [--json FILE] [--shard K/N --jsonl FILE]\n"
    "        CDT of each input PLC with cdt3 and TetGen, every output verified\n"
    "  merge SHARD.jsonl... [--json FILE]\n"
    "        the shards of one mesh command (--shard K/N) as one result set\n"
    "\n"
    "`cdt3-bench dt --help`, `cdt3-bench mesh --help` and `cdt3-bench merge --help`\n"
    "list every option. On a terminal, stderr shows a progress bar (--progress-fd N:\n"
    "on file descriptor N).\n";

int main(int argc, char **argv) {
  if (argc < 2) {
    fputs(usage, stderr);
    return 2;
  }
  const char *cmd = argv[1];
  if (!strcmp(cmd, "dt")) return bn_dt_main(argc - 1, argv + 1);
  if (!strcmp(cmd, "mesh")) return bn_mesh_main(argc - 1, argv + 1);
  if (!strcmp(cmd, "merge")) return bn_merge_main(argc - 1, argv + 1);
  if (!strcmp(cmd, "help") || !strcmp(cmd, "--help") || !strcmp(cmd, "-h")) {
    fputs(usage, stdout);
    return 0;
  }
  return bn_fail(2, "unknown command '%s' (see cdt3-bench --help)", cmd);
}
