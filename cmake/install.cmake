# Installation: libcdt3 (static; with BUILD_SHARED_LIBS also shared), cdt3.h,
# the programs cdt3, cdt3-verify and cdt3-bench, their man pages (from their
# --help, by help2man), a pkg-config file and a CMake package.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(CDT3_LIB_TARGETS cdt3)
if(BUILD_SHARED_LIBS)
  # cdt3::cdt3 is the shared library; the static one stays as cdt3::cdt3_static.
  set_target_properties(cdt3 PROPERTIES EXPORT_NAME cdt3_static)
  list(APPEND CDT3_LIB_TARGETS cdt3_shared)
endif()
install(TARGETS ${CDT3_LIB_TARGETS} EXPORT cdt3Targets
        ARCHIVE DESTINATION lib
        LIBRARY DESTINATION lib
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES ${PROJECT_SOURCE_DIR}/algo/include/cdt3.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS cdt3_cli cdt3-verify cdt3-bench RUNTIME DESTINATION bin)
install(EXPORT cdt3Targets NAMESPACE cdt3:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/cdt3)

configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/cdt3Config.cmake.in
                              ${CMAKE_BINARY_DIR}/cdt3Config.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/cdt3)
write_basic_package_version_file(${CMAKE_BINARY_DIR}/cdt3ConfigVersion.cmake
                                 VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_BINARY_DIR}/cdt3Config.cmake ${CMAKE_BINARY_DIR}/cdt3ConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/cdt3)

# pkg-config: a static library needs its dependencies on the consumer's link
# line (Libs); a shared one carries them itself (Libs.private, for --static).
if(BUILD_SHARED_LIBS)
  set(CDT3_PC_LIBS "")
  set(CDT3_PC_LIBS_PRIVATE "${CDT3_LIB_DEPS_LINK}")
else()
  set(CDT3_PC_LIBS " ${CDT3_LIB_DEPS_LINK}")
  set(CDT3_PC_LIBS_PRIVATE "")
endif()
configure_file(${PROJECT_SOURCE_DIR}/cmake/cdt3.pc.in ${CMAKE_BINARY_DIR}/cdt3.pc @ONLY)
install(FILES ${CMAKE_BINARY_DIR}/cdt3.pc DESTINATION lib/pkgconfig)

# Man pages: help2man on each program's --help (and its subcommands' --help).
if(CDT3_MANPAGES)
  find_program(CDT3_HELP2MAN help2man)
  if(CDT3_HELP2MAN)
    set(pages "")
    foreach(spec "cdt3_cli|cdt3|constrained Delaunay tetrahedralization of 3D PLCs|mesh convert perturb"
                 "cdt3-verify|cdt3-verify|exact certificate that a mesh is a CDT of a PLC|"
                 "cdt3-bench|cdt3-bench|times cdt3 against CGAL and TetGen, every output verified|dt mesh")
      string(REPLACE "|" ";" f "${spec}")
      list(GET f 0 tgt)
      list(GET f 1 prog)
      list(GET f 2 what)
      list(GET f 3 subs)
      separate_arguments(subs UNIX_COMMAND "${subs}")
      set(page ${CMAKE_BINARY_DIR}/man/${prog}.1)
      add_custom_command(OUTPUT ${page}
        COMMAND bash ${PROJECT_SOURCE_DIR}/cmake/manpage.sh ${CDT3_HELP2MAN} $<TARGET_FILE:${tgt}>
                ${PROJECT_VERSION} "${what}" ${page} ${subs}
        DEPENDS ${tgt} ${PROJECT_SOURCE_DIR}/cmake/manpage.sh
        COMMENT "man page ${prog}.1" VERBATIM)
      list(APPEND pages ${page})
    endforeach()
    add_custom_target(cdt3_manpages ALL DEPENDS ${pages})
    install(FILES ${pages} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
  else()
    message(WARNING "help2man not found: no man pages are built or installed (scripts/deps installs it)")
  endif()
endif()
