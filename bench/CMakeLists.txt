# cdt3-bench: the Delaunay bench (dt) and the PLC bench (mesh). The driver is C;
# the peers (CGAL, TetGen) are C++ behind a C interface in peers/.
add_subdirectory(peers)

# Everything but main.c, so the unit tests link the same code.
add_library(bn STATIC bn_cli.c bn_rng.c bn_points.c bn_stats.c bn_jsonw.c bn_jsonr.c bn_tetset.c
                      bn_child.c bn_dt.c bn_proc.c bn_fs.c bn_inputs.c bn_tgout.c bn_bar.c
                      bn_mesh.c bn_merge.c)
target_include_directories(bn PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(bn PUBLIC cdt3 bn_peers m)

add_executable(cdt3-bench main.c)
target_link_libraries(cdt3-bench PRIVATE bn)
if(CDT3_PEERS)
  # the C++ peers need the C++ runtime at link time
  set_target_properties(cdt3-bench PROPERTIES LINKER_LANGUAGE CXX)
endif()
if(CDT3_TESTS)
  add_subdirectory(tests)
endif()
