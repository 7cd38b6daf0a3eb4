# segments module: phase 2, segment recovery.
cdt3_module(segments DEPS ct SOURCES segrec.c segdt.c segout.c)
cdt3_test(test_segrec SOURCES tests/test_segrec.c)
cdt3_test(test_segrec_corpus SOURCES tests/test_segrec.c ARGS --corpus)
cdt3_script_test(verify_phase2 algo/segments/tests/verify_phase2.sh)
