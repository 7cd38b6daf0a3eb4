# Compiler settings shared by every target, and test helpers.

# Geometry depends on IEEE double arithmetic as written: no contraction into
# fused multiply-adds (it breaks floating-point filters), never fast-math.
add_compile_options(-ffp-contract=off -fno-fast-math)
if(CMAKE_C_COMPILER_ID MATCHES "GNU|Clang")
  add_compile_options(-Wall -Wextra -Wpedantic -Wshadow -Wpointer-arith -Wcast-qual
                      -Wformat=2 -Wundef)
  add_compile_options($<$<COMPILE_LANGUAGE:C>:-Wstrict-prototypes>
                      $<$<COMPILE_LANGUAGE:C>:-Wmissing-prototypes>)
  if(CDT3_WERROR)
    add_compile_options(-Werror)
  endif()
endif()
# Self-checks of invariants that input must never break (e.g. a merged
# duplicate point referenced again, phase 3's constrained Delaunay property
# after every step): on in Debug and sanitizer builds and with -DCDT3_CHECKS=ON,
# where they end the run with an internal error instead of passing silently.
if(CDT3_SANITIZE OR CDT3_CHECKS OR CMAKE_BUILD_TYPE STREQUAL "Debug")
  add_compile_definitions(CDT3_CHECKS=1)
else()
  add_compile_definitions(CDT3_CHECKS=0)
endif()
if(CDT3_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
endif()

set(CDT3_SHARED_CORPORA "${PROJECT_SOURCE_DIR}/../shared/corpora" CACHE PATH
    "Team corpora (optional; tests that need them skip when absent)")

# cdt3_module(NAME SOURCES... [DEPS module...]) -- one module of libcdt3 (the folder
# algo/NAME) as an OBJECT library whose objects go into libcdt3. It compiles with the
# public header, its own folder and the folders of the modules it depends on (DEPS,
# transitively), nothing else: modules include each other's headers by name
# ("delaunay.h"), so an include against the dependency order fails to compile.
function(cdt3_module name)
  cmake_parse_arguments(M "" "" "SOURCES;DEPS" ${ARGN})
  add_library(cdt3_${name} OBJECT ${M_SOURCES})
  set_target_properties(cdt3_${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  target_include_directories(cdt3_${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
                             ${PROJECT_SOURCE_DIR}/algo/include)
  foreach(d ${M_DEPS})
    target_link_libraries(cdt3_${name} PUBLIC cdt3_${d})
  endforeach()
  target_sources(cdt3 PRIVATE $<TARGET_OBJECTS:cdt3_${name}>)
  set_property(GLOBAL APPEND PROPERTY CDT3_MODULES cdt3_${name})
  set_property(GLOBAL APPEND PROPERTY CDT3_MODULE_DIRS ${CMAKE_CURRENT_SOURCE_DIR})
endfunction()

# cdt3_internal_includes(TARGET) -- a test or tool that may use any module's internal
# headers: algo/ (for "module/header.h") and every module folder.
function(cdt3_internal_includes target)
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR}/algo
                             ${PROJECT_SOURCE_DIR}/algo/include ${PROJECT_SOURCE_DIR}/tests/lib)
  foreach(m core predicates plc io perturb delaunay cdt2d ct segments facets carve classic pipeline)
    if(EXISTS ${PROJECT_SOURCE_DIR}/algo/${m})
      target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR}/algo/${m})
    endif()
  endforeach()
endfunction()

# cdt3_test(NAME SOURCES... [LABELS l...]) -- a unit test executable linked with
# libcdt3 that may use internal headers. Exit code 77 means "skipped".
function(cdt3_test name)
  if(NOT CDT3_TESTS)
    return()
  endif()
  cmake_parse_arguments(T "" "" "SOURCES;LABELS;LIBS;ARGS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE cdt3 ${T_LIBS})
  cdt3_internal_includes(${name})
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  add_test(NAME ${name} COMMAND ${name} ${T_ARGS})
  set_tests_properties(${name} PROPERTIES SKIP_RETURN_CODE 77
                       ENVIRONMENT "CDT3_SRC=${PROJECT_SOURCE_DIR};CDT3_BIN=${CMAKE_BINARY_DIR}/bin;CDT3_CORPORA=${CDT3_SHARED_CORPORA}")
  if(T_LABELS)
    set_tests_properties(${name} PROPERTIES LABELS "${T_LABELS}")
  endif()
endfunction()

# cdt3_script_test(NAME SCRIPT [ARGS...]) -- a shell test run from the source tree.
function(cdt3_script_test name script)
  if(NOT CDT3_TESTS)
    return()
  endif()
  cmake_parse_arguments(T "" "" "ARGS;LABELS" ${ARGN})
  add_test(NAME ${name} COMMAND bash ${script} ${T_ARGS} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(${name} PROPERTIES SKIP_RETURN_CODE 77
                       ENVIRONMENT "CDT3_SRC=${PROJECT_SOURCE_DIR};CDT3_BIN=${CMAKE_BINARY_DIR}/bin;CDT3_BUILD=${CMAKE_BINARY_DIR};CDT3_CORPORA=${CDT3_SHARED_CORPORA}")
  if(T_LABELS)
    set_tests_properties(${name} PROPERTIES LABELS "${T_LABELS}")
  endif()
endfunction()
