# classic module: `--algo classic`, the TetGen 1.4.2 baseline (Si & Gaertner 2005).
cdt3_module(classic DEPS carve segments SOURCES cl_util.c cl_segments.c cl_cocirc.c cl_region.c cl_cavity.c cl_pipeline.c)
cdt3_test(test_classic SOURCES tests/test_classic.c)
cdt3_script_test(classic_cli algo/classic/tests/test_classic_cli.sh)
cdt3_script_test(classic_corpus algo/classic/tests/test_classic_corpus.sh LABELS slow)
cdt3_script_test(classic_calibrate_script algo/classic/tests/test_calibrate_script.sh)
