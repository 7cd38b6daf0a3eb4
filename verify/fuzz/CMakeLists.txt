# The differential fuzzers of the PLC readers (-DCDT3_FUZZ=ON with clang):
# fuzz_plcdiff_FMT reads each input with the verifier's reader and with
# libcdt3's and aborts when they disagree. Built and run by algo/io/fuzz/run.sh
# beside the readers' own fuzzers.
foreach(fmt node poly smesh off stl ply obj medit)
  add_executable(fuzz_plcdiff_${fmt} fuzz_plcdiff.c)
  target_compile_definitions(fuzz_plcdiff_${fmt} PRIVATE FUZZ_FORMAT="${fmt}")
  cdt3_internal_includes(fuzz_plcdiff_${fmt})
  target_include_directories(fuzz_plcdiff_${fmt} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../tests)
  target_compile_options(fuzz_plcdiff_${fmt} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(fuzz_plcdiff_${fmt} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(fuzz_plcdiff_${fmt} PRIVATE cdt3verify cdt3)
  set_target_properties(fuzz_plcdiff_${fmt} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)
endforeach()
