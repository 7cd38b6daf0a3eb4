# plc module: the PLC container, validation, facet merging, preparation.
cdt3_module(plc DEPS core predicates SOURCES plc.c prep.c clean.c merge.c check.c grid.c rank.c split.c)
cdt3_test(test_plc SOURCES tests/test_plc.c)
cdt3_test(test_prep SOURCES tests/test_prep.c)
cdt3_script_test(plc_invalid_cli algo/plc/tests/invalid_cli.sh)
cdt3_script_test(plc_issue7 algo/plc/tests/issue7.sh)
