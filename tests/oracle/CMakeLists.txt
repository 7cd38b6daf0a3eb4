# cgal-selfx: the independent oracle of the structural fuzzer (scripts/fuzz
# --structural), CGAL 5.5's self-intersection test with an exact kernel.
# Built when Debian's libcgal-dev (with GMP and MPFR) is found; not in the
# sanitizer build, whose fuzzing runs use the Release build's oracle.
find_path(CDT3_CGAL_PMP_INCLUDE CGAL/Polygon_mesh_processing/self_intersections.h)
find_library(CDT3_ORACLE_GMP gmp)
find_library(CDT3_ORACLE_MPFR mpfr)
if(CDT3_CGAL_PMP_INCLUDE AND CDT3_ORACLE_GMP AND CDT3_ORACLE_MPFR AND NOT CDT3_SANITIZE)
  add_executable(cgal_selfx cgal_selfx.cpp)
  set_target_properties(cgal_selfx PROPERTIES OUTPUT_NAME cgal-selfx)
  target_include_directories(cgal_selfx SYSTEM PRIVATE ${CDT3_CGAL_PMP_INCLUDE})
  target_link_libraries(cgal_selfx PRIVATE ${CDT3_ORACLE_MPFR} ${CDT3_ORACLE_GMP})
  cdt3_script_test(oracle_selfx tests/oracle/test_selfx.sh)
  # the structural fuzzer against it, a short fixed budget (scripts/repro runs the campaign)
  cdt3_script_test(fuzz_structural_smoke scripts/fuzz.d/tests/test_structural.sh LABELS nosan)
endif()
