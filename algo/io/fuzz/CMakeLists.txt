# libFuzzer targets, one per reader (-DCDT3_FUZZ=ON with clang). The library
# gets coverage instrumentation (algo/CMakeLists.txt); ASan+UBSan come from CDT3_SANITIZE, which
# run.sh turns on with this option.
if(NOT CMAKE_C_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "CDT3_FUZZ needs clang: -DCMAKE_C_COMPILER=clang")
endif()
foreach(fmt node poly smesh off stl ply obj medit)
  add_executable(fuzz_${fmt} fuzz_reader.c)
  target_compile_definitions(fuzz_${fmt} PRIVATE FUZZ_FORMAT="${fmt}")
  cdt3_internal_includes(fuzz_${fmt})
  target_compile_options(fuzz_${fmt} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(fuzz_${fmt} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(fuzz_${fmt} PRIVATE cdt3)
  set_target_properties(fuzz_${fmt} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)
endforeach()
