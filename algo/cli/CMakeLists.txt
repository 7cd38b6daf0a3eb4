add_executable(cdt3_cli main.c cmd_mesh.c cmd_convert.c cmd_perturb.c cli_files.c cli_report.c)
set_target_properties(cdt3_cli PROPERTIES OUTPUT_NAME cdt3)
target_link_libraries(cdt3_cli PRIVATE cdt3)
target_include_directories(cdt3_cli PRIVATE ${PROJECT_SOURCE_DIR}/algo/perturb ${PROJECT_SOURCE_DIR}/algo/plc
                           ${PROJECT_SOURCE_DIR}/algo/core ${PROJECT_SOURCE_DIR}/algo/predicates)
