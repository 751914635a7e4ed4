add_executable(creepdem_cli main.cpp sweep_command.cpp)
set_target_properties(creepdem_cli PROPERTIES OUTPUT_NAME creepdem RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_link_libraries(creepdem_cli PRIVATE creepdem CLI11::CLI11 MPI::MPI_CXX creepdem_warnings)
# The C API only, without the deprecated C++ bindings that mpi.h would otherwise declare.
target_compile_definitions(creepdem_cli PRIVATE OMPI_SKIP_MPICXX=1)
