# segments module: phase 2, segment recovery.
cdt3_module(segments DEPS ct SOURCES segrec.c segdt.c segout.c)
# sqrt without errno (segrec.c never reads errno): the candidate loops
# with a square root vectorize. The same correctly rounded IEEE results.
set_source_files_properties(segrec.c PROPERTIES COMPILE_OPTIONS -fno-math-errno)
cdt3_test(test_segrec SOURCES tests/test_segrec.c)
cdt3_test(test_segrec_corpus SOURCES tests/test_segrec.c ARGS --corpus)
cdt3_script_test(verify_phase2 algo/segments/tests/verify_phase2.sh)
