# PLC corpora: corpora/generate (Python 3, stdlib) writes the generated set;
# corpora/manifest lists real models that scripts/fetch-corpora downloads.
cdt3_script_test(corpora_generate corpora/tests/test_generate.sh)
cdt3_script_test(corpora_generate_large corpora/tests/test_generate_large.sh)
cdt3_script_test(corpora_fetch corpora/tests/test_fetch.sh)
# The perturbed-coplanar fuzzer (scripts/fuzz) on a short budget; many subprocesses.
cdt3_script_test(fuzz_smoke scripts/fuzz.d/tests/test_fuzz.sh LABELS nosan)
# The paper outputs of scripts/report (tables as CSV and LaTeX, figures as PDF and SVG).
cdt3_script_test(report_outputs scripts/report/tests/test_report.sh LABELS nosan)
