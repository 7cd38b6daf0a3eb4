# libcdt3 and the cdt3 command line. Each module folder is an OBJECT library
# (cdt3_module) whose objects make up libcdt3, the static library every program
# and test links (the tests use internal headers and symbols); modules depend
# one way, in this order, and see only the headers of the modules they depend on.
add_library(cdt3 STATIC)
set_target_properties(cdt3 PROPERTIES OUTPUT_NAME cdt3 POSITION_INDEPENDENT_CODE ON LINKER_LANGUAGE C)
target_include_directories(cdt3 PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                       $<INSTALL_INTERFACE:include>)
# The library's own dependencies (zlib: the binary .vtu; POSIX threads: the
# parallel Delaunay phase), also for the pkg-config file and the CMake package
# (cmake/install.cmake).
find_package(ZLIB REQUIRED)
find_package(Threads REQUIRED)
set(CDT3_LIB_DEPS m ZLIB::ZLIB Threads::Threads)
set(CDT3_LIB_DEPS_LINK "-lm -lz -pthread" PARENT_SCOPE)
target_link_libraries(cdt3 PUBLIC ${CDT3_LIB_DEPS})

add_subdirectory(core)
add_subdirectory(predicates)
add_subdirectory(plc)
add_subdirectory(io)
add_subdirectory(perturb)
add_subdirectory(delaunay)
add_subdirectory(cdt2d)
add_subdirectory(ct)
add_subdirectory(segments)
add_subdirectory(facets)
add_subdirectory(carve)
add_subdirectory(classic)
add_subdirectory(pipeline)
add_subdirectory(cli)

get_property(CDT3_MODULE_TARGETS GLOBAL PROPERTY CDT3_MODULES)
if(CDT3_FUZZ) # coverage instrumentation of the whole library for libFuzzer (io/fuzz)
  foreach(m ${CDT3_MODULE_TARGETS})
    target_compile_options(${m} PRIVATE -fsanitize=fuzzer-no-link)
  endforeach()
endif()


# libcdt3.so (-DBUILD_SHARED_LIBS=ON): the same objects; it exports the public
# cdt3_ names of cdt3.h only (cmake/cdt3.map) and must resolve every symbol.
if(BUILD_SHARED_LIBS)
  set(objs)
  foreach(m ${CDT3_MODULE_TARGETS})
    list(APPEND objs $<TARGET_OBJECTS:${m}>)
  endforeach()
  add_library(cdt3_shared SHARED ${objs})
  set_target_properties(cdt3_shared PROPERTIES OUTPUT_NAME cdt3 EXPORT_NAME cdt3
                        VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}
                        LINK_DEPENDS ${PROJECT_SOURCE_DIR}/cmake/cdt3.map)
  target_include_directories(cdt3_shared PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                $<INSTALL_INTERFACE:include>)
  target_link_libraries(cdt3_shared PRIVATE ${CDT3_LIB_DEPS})
  target_link_options(cdt3_shared PRIVATE -Wl,--version-script=${PROJECT_SOURCE_DIR}/cmake/cdt3.map
                      -Wl,--no-undefined)
endif()
