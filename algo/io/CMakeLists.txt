# io module: readers and writers, one file per format.
cdt3_module(io DEPS core plc SOURCES io.c io_text.c io_tetgen.c io_node.c io_poly.c io_smesh.c io_off.c io_obj.c io_medit.c io_stl.c io_ply.c io_write_plc.c io_write_mesh.c io_vtu.c io_neigh.c io_read_mesh.c)
cdt3_test(test_io_read SOURCES tests/test_io_read.c)
cdt3_test(test_io_write SOURCES tests/test_io_write.c)
cdt3_test(test_io_corpus SOURCES tests/test_io_corpus.c)
cdt3_script_test(io_cli_convert algo/io/tests/cli_convert.sh)
if(CDT3_FUZZ)
  add_subdirectory(fuzz)
elseif(NOT CDT3_SANITIZE)
  # Builds the fuzz targets in their own clang build dir and runs each briefly.
  cdt3_script_test(io_fuzz algo/io/fuzz/run.sh ARGS 3 ${CMAKE_BINARY_DIR}/fuzz-build
                   LABELS "fuzz;nosan")
endif()
