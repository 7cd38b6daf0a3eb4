# core module: context, accounted allocator, errors, events, mesh container, stats, files.
cdt3_module(core SOURCES ctx.c fileio.c mesh.c sort.c stats.c)
cdt3_test(test_core SOURCES tests/test_core.c)
