# cdt3-verify: the independent exact verifier (see verify/README.md). It links
# no code of algo/: its own PLC and mesh readers, all geometry its own, on GMP.
# Tests may link libcdt3 too (the differential reader test, meshes made by cdt3).
find_path(GMP_INCLUDE_DIR gmp.h REQUIRED)
find_library(GMP_LIBRARY gmp REQUIRED)
find_package(Threads REQUIRED)

add_library(cdt3verify STATIC
  src/vf_util.c src/vf_mem.c src/vf_num.c src/vf_par.c src/vf_hash.c src/vf_text.c
  src/vf_rd.c src/vf_rd_tetgen.c src/vf_rd_surf.c src/vf_rd_stl.c src/vf_rd_ply.c
  src/vf_mesh.c src/vf_order.c src/vf_plc.c src/vf_input.c src/vf_json.c
  src/vf_topo.c src/vf_tedge.c src/vf_locate.c src/vf_domain.c src/vf_tri2d.c src/vf_geom.c src/vf_angle.c src/vf_maudit.c src/vf_region.c
  src/vf_facet.c src/vf_facet_extra.c src/vf_verify.c src/vf_check_v.c src/vf_check_t.c
  src/vf_check_s.c src/vf_check_f.c src/vf_check_d.c src/vf_check_n.c src/vf_check_r.c
  src/vf_report.c src/vf_ftri.c src/vf_check_p.c)
target_include_directories(cdt3verify PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src ${GMP_INCLUDE_DIR})
target_link_libraries(cdt3verify PUBLIC ${GMP_LIBRARY} Threads::Threads m)
target_compile_definitions(cdt3verify PUBLIC VF_VERSION="${PROJECT_VERSION}")

add_executable(cdt3-verify src/main.c)
if(CDT3_FUZZ)
  add_subdirectory(fuzz)
endif()
target_link_libraries(cdt3-verify PRIVATE cdt3verify)

# Tests: exact predicates, the mutation suite, TetGen's outputs, the command line.
function(vf_test name)
  if(NOT CDT3_TESTS)
    return()
  endif()
  cmake_parse_arguments(T "" "EXE" "SOURCES;LABELS;ARGS" ${ARGN})
  if(NOT T_EXE)
    set(T_EXE ${name})
    add_executable(${name} ${T_SOURCES})
    target_link_libraries(${name} PRIVATE cdt3verify cdt3)
    target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests/lib
                               ${CMAKE_CURRENT_SOURCE_DIR}/tests)
    set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  endif()
  add_test(NAME ${name} COMMAND ${T_EXE} ${T_ARGS})
  set_tests_properties(${name} PROPERTIES SKIP_RETURN_CODE 77
                       ENVIRONMENT "CDT3_CORPORA=${CDT3_SHARED_CORPORA}")
  if(T_LABELS)
    set_tests_properties(${name} PROPERTIES LABELS "${T_LABELS}")
  endif()
endfunction()
vf_test(test_vf_mutation SOURCES tests/test_vf_mutation.c)
vf_test(test_vf_num SOURCES tests/test_vf_num.c)
vf_test(test_vf_tri2d SOURCES tests/test_vf_tri2d.c)
vf_test(test_vf_gaps SOURCES tests/test_vf_gaps.c)
# The verifier's PLC readers against libcdt3's: built-in cases here, every
# corpus file in verify_plcread_corpus (the script passes the files).
vf_test(test_vf_plcread SOURCES tests/test_vf_plcread.c)
if(TARGET test_vf_plcread) # not with CDT3_TESTS=OFF
  cdt3_internal_includes(test_vf_plcread)
endif()
# 65000 separate parts: more location work than the first version's cap allowed
vf_test(test_vf_gaps_many_parts EXE test_vf_gaps ARGS --many-parts LABELS slow)
cdt3_script_test(verify_plcread_corpus verify/tests/plcread_corpus.sh)
cdt3_script_test(verify_cli verify/tests/cli.sh)
cdt3_script_test(verify_plc_check verify/tests/plc_check.sh)
cdt3_script_test(verify_plc_corpus verify/tests/plc_corpus.sh)
cdt3_script_test(verify_issue7 verify/tests/issue7.sh)
cdt3_script_test(verify_enclosed_ring verify/tests/enclosed_ring.sh)
# Segments absent from a carved mesh: only those wholly outside its closure.
cdt3_script_test(verify_outside_segments verify/tests/outside_segments.sh)
cdt3_script_test(verify_open_faces verify/tests/open_faces.sh)
# An absent facet cell whose boundary touches itself at a vertex (a sliver gap).
cdt3_script_test(verify_pinched_cells verify/tests/pinched_cells.sh)
# A needle facet whose subfaces project flat on its first plane: tiled on its second.
cdt3_script_test(verify_needle_plane verify/tests/needle_plane.sh)
# Hand-made wrong meshes of every class once certified (cdt3 and TetGen meshes
# of cubes): each rejected by its check.
cdt3_script_test(verify_wrong_meshes verify/tests/wrong_meshes.sh LABELS nosan)
# Shuffled rows and ignored claims leave every verdict unchanged (100 meshes).
cdt3_script_test(verify_row_order verify/tests/row_order.sh LABELS nosan)
# The floating-point filters never change the report (--no-filter, 160 meshes).
cdt3_script_test(verify_filters verify/tests/filters.sh LABELS nosan)
# Random local edits of valid meshes, each rejected by its check (240 mutants).
cdt3_script_test(verify_adversarial verify/tests/adversarial.sh LABELS nosan)
# Runs the TetGen peer and Python: Release pass only.
cdt3_script_test(verify_tetgen_foreign verify/tests/tetgen_foreign.sh LABELS nosan)
