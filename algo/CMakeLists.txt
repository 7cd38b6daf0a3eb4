# libcdt3 and the cdt3 command line. Each module folder adds its own sources
# to cdt3, the static library every program and test links (the tests use
# internal headers and symbols).
add_library(cdt3 STATIC)
set_target_properties(cdt3 PROPERTIES OUTPUT_NAME cdt3 POSITION_INDEPENDENT_CODE ON)
target_include_directories(cdt3 PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                       $<INSTALL_INTERFACE:include>)
# The library's own dependencies (zlib: the binary .vtu), also for the
# pkg-config file and the CMake package (cmake/install.cmake).
find_package(ZLIB REQUIRED)
set(CDT3_LIB_DEPS m ZLIB::ZLIB)
set(CDT3_LIB_DEPS_LINK "-lm -lz" PARENT_SCOPE)
target_link_libraries(cdt3 PUBLIC ${CDT3_LIB_DEPS})

add_subdirectory(core)
add_subdirectory(plc)
add_subdirectory(io)
add_subdirectory(predicates)
add_subdirectory(delaunay)
add_subdirectory(segments)
add_subdirectory(facets)
add_subdirectory(carve)
add_subdirectory(classic)
add_subdirectory(perturb)
add_subdirectory(cli)


# libcdt3.so (-DBUILD_SHARED_LIBS=ON): the same objects; it exports the public
# cdt3_ names of cdt3.h only (cmake/cdt3.map) and must resolve every symbol.
if(BUILD_SHARED_LIBS)
  add_library(cdt3_shared SHARED $<TARGET_OBJECTS:cdt3>)
  set_target_properties(cdt3_shared PROPERTIES OUTPUT_NAME cdt3 EXPORT_NAME cdt3
                        VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}
                        LINK_DEPENDS ${PROJECT_SOURCE_DIR}/cmake/cdt3.map)
  target_include_directories(cdt3_shared PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                $<INSTALL_INTERFACE:include>)
  target_link_libraries(cdt3_shared PRIVATE ${CDT3_LIB_DEPS})
  target_link_options(cdt3_shared PRIVATE -Wl,--version-script=${PROJECT_SOURCE_DIR}/cmake/cdt3.map
                      -Wl,--no-undefined)
endif()
