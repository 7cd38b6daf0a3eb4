# End-to-end tests: `cdt3 mesh` then `cdt3-verify` on whole inputs (scripts in
# this folder, helpers in lib.sh), and the domain/output through the API.
cdt3_test(test_carve SOURCES test_carve.c)
cdt3_test(test_progress SOURCES test_progress.c)
cdt3_script_test(e2e_examples tests/e2e/examples.sh)
cdt3_script_test(e2e_errors tests/e2e/errors.sh)
cdt3_script_test(e2e_files tests/e2e/files.sh)
# binary and ASCII .vtu, .face.vtu, .neigh, -z read back by meshio and VTK (Python: Release only)
cdt3_script_test(e2e_outputs tests/e2e/outputs.sh LABELS nosan)
cdt3_script_test(e2e_messy tests/e2e/messy.sh)
# stderr: phase lines, progress on a terminal, -q/-v/-vv, --time-limit (a run of seconds: Release only)
cdt3_script_test(e2e_progress tests/e2e/progress.sh LABELS nosan)
cdt3_script_test(e2e_bars tests/e2e/bars.sh LABELS nosan)
cdt3_script_test(e2e_generated tests/e2e/generated.sh)
cdt3_script_test(e2e_corpora tests/e2e/corpora.sh)
cdt3_script_test(e2e_determinism tests/e2e/determinism.sh)
cdt3_script_test(e2e_perturbed_quick tests/e2e/perturbed.sh ARGS quick)
# every generated PLC and corpus file, rotated and jittered: a few minutes
cdt3_script_test(e2e_perturbed_full tests/e2e/perturbed.sh ARGS full LABELS slow)
# a warped internal membrane crossed everywhere: every route of phase 3
cdt3_script_test(e2e_membranes tests/e2e/membranes.sh)
# 81,920 triangles merged into 1,387 facets with Steiner points on their segments (seconds: Release only)
cdt3_script_test(e2e_merged_large tests/e2e/merged_large.sh LABELS "slow;nosan")
