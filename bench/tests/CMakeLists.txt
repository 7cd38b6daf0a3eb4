# Tests of cdt3-bench. The unit test needs no peers and runs under the
# sanitizers; dt_bench_peers needs CGAL and TetGen (label nosan).
cdt3_test(test_bench_units SOURCES test_bench_units.c LIBS bn)
cdt3_script_test(bench_dt_alone bench/tests/dt_bench.sh ARGS alone)
add_dependencies(test_bench_units cdt3-bench)
if(CDT3_PEERS)
  set_target_properties(test_bench_units PROPERTIES LINKER_LANGUAGE CXX)
endif()
if(CDT3_PEERS)
  cdt3_script_test(bench_dt_peers bench/tests/dt_bench.sh ARGS peers LABELS nosan)
endif()
cdt3_script_test(bench_mesh bench/tests/mesh_bench.sh)
cdt3_script_test(bench_shard bench/tests/mesh_shard.sh)
# A real single-node Slurm (munged, slurmctld, slurmd started by the test), the
# sharded bench as an array job; skipped (77) when the services cannot start.
cdt3_script_test(bench_slurm scripts/slurm/tests/test_slurm.sh LABELS "slurm;nosan")
