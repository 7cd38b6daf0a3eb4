# Cross-module tests: installation, end-to-end runs.
# Not under sanitizers: the consumers link the library without their runtimes.
cdt3_script_test(install_consumer tests/install/run.sh LABELS install nosan)
# A second build with BUILD_SHARED_LIBS=ON (no tests, no peers), then its install.
cdt3_script_test(shared_build tests/install/shared_build.sh ARGS ${CMAKE_BINARY_DIR}/shared-build
                 LABELS install nosan)
set_tests_properties(shared_build PROPERTIES FIXTURES_SETUP shared_build RESOURCE_LOCK shared_build)
cdt3_script_test(install_shared tests/install/run.sh ARGS ${CMAKE_BINARY_DIR}/shared-build
                 LABELS install nosan)
set_tests_properties(install_shared PROPERTIES FIXTURES_REQUIRED shared_build RESOURCE_LOCK shared_build)
# The Python package: pip install ./python into a fresh venv (reusing the
# shared build), then its pytest suite.
cdt3_script_test(python_package python/tests/run.sh LABELS install nosan python)
set_tests_properties(python_package PROPERTIES FIXTURES_REQUIRED shared_build RESOURCE_LOCK shared_build)
add_subdirectory(e2e)
# The scale bench's RESULTS.md section (scripts/report/large.py) on a hand-made bench output.
cdt3_script_test(report_large scripts/report/tests/test_large.sh)
add_subdirectory(oracle)
cdt3_script_test(layering tests/layering.sh)
