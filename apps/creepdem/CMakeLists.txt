add_executable(creepdem_cli main.cpp sweep_command.cpp)
set_target_properties(creepdem_cli PROPERTIES OUTPUT_NAME creepdem RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_link_libraries(creepdem_cli PRIVATE creepdem CLI11::CLI11 MPI::MPI_CXX creepdem_warnings)
# The C API only, without the deprecated C++ bindings that mpi.h would otherwise declare.
target_compile_definitions(creepdem_cli PRIVATE OMPI_SKIP_MPICXX=1)

# The commit the build comes from, for --version ("unknown" outside a git checkout). The
# configure step runs again whenever HEAD or its branch moves, so the number stays current.
set(creepdem_commit "unknown")
find_package(Git QUIET)
if(GIT_FOUND)
  execute_process(COMMAND ${GIT_EXECUTABLE} rev-parse --short=12 HEAD WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                  OUTPUT_VARIABLE head OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE no_head)
  execute_process(COMMAND ${GIT_EXECUTABLE} rev-parse --absolute-git-dir WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                  OUTPUT_VARIABLE git_dir OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  execute_process(COMMAND ${GIT_EXECUTABLE} symbolic-ref -q HEAD WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                  OUTPUT_VARIABLE branch OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  if(NOT no_head AND head)
    set(creepdem_commit ${head})
    foreach(moves HEAD ${branch} packed-refs)
      if(EXISTS ${git_dir}/${moves})
        set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${git_dir}/${moves})
      endif()
    endforeach()
  endif()
endif()
target_compile_definitions(creepdem_cli PRIVATE CREEPDEM_COMMIT="${creepdem_commit}")
