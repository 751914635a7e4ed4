add_executable(creepdem_cli main.cpp)
set_target_properties(creepdem_cli PROPERTIES OUTPUT_NAME creepdem RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_link_libraries(creepdem_cli PRIVATE creepdem CLI11::CLI11 creepdem_warnings)
