# delaunay module: phase 1 (Delaunay tetrahedralization) and the mutable
# tetrahedralization the later phases edit.
cdt3_module(delaunay DEPS core predicates SOURCES dt_core.c dt_sort.c dt_walk.c dt_cavity.c dt_insert.c dt_build.c dt_replace.c
                            dt_export.c dt_canon.c dt_par.c)
target_link_libraries(cdt3_delaunay PUBLIC Threads::Threads) # dt_par.c: POSIX threads

# dt_check.c is the exact checker every test runs on its tetrahedralizations.
cdt3_test(test_delaunay SOURCES tests/test_delaunay.c tests/dt_check.c)
cdt3_test(test_delaunay_big SOURCES tests/test_delaunay.c tests/dt_check.c ARGS --big LABELS slow)
cdt3_test(test_dt_pipeline SOURCES tests/test_dt_pipeline.c)
cdt3_test(test_dt_threads SOURCES tests/test_delaunay.c tests/dt_check.c ARGS --threads)

# dt_perf: a profiling driver (not a test): dt_perf N [DIST] [THREADS] [REPEAT] [SEED].
if(CDT3_TESTS)
  add_executable(dt_perf tests/dt_perf.c)
  target_link_libraries(dt_perf PRIVATE cdt3)
  cdt3_internal_includes(dt_perf)
  set_target_properties(dt_perf PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
endif()
