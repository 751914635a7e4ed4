find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(creepdem_tests
  test_collision.cpp
  test_contact_kernels.cpp
  test_law_registry.cpp
  test_rate_and_state.cpp
  test_hertz_mindlin.cpp
  test_rolling.cpp
  test_twisting.cpp
  test_wall_friction.cpp
  test_stress_paths.cpp
  test_periodic_cell.cpp
  test_simple_shear.cpp
  test_stress_schedule.cpp
  test_tangential.cpp
  test_conservation.cpp
  test_neighbour_list.cpp
  test_wall_neighbours.cpp
  test_stress.cpp
  test_scenario.cpp
  test_sphere_file.cpp
  test_cli_runs.cpp
  test_rate_process.cpp
  test_rate_process_stages.cpp
  test_protocols.cpp
  test_threads.cpp
  test_creep_rate.cpp
  test_spatial_order.cpp
  test_lane_copy.cpp
  test_checkpoint.cpp
  test_checkpoint_formats.cpp
  test_paraview.cpp
  test_sweep.cpp
  test_acceleration.cpp
  test_health.cpp
  test_run_folder.cpp
  test_fuzz.cpp
)
target_link_libraries(creepdem_tests PRIVATE creepdem GTest::gtest_main creepdem_warnings)
target_compile_definitions(creepdem_tests PRIVATE
  CREEPDEM_CLI="$<TARGET_FILE:creepdem_cli>"
  CREEPDEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(creepdem_tests creepdem_cli)
# One OpenMP thread per test: ctest runs tests side by side; the thread test sets its own.
gtest_discover_tests(creepdem_tests DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT "OMP_NUM_THREADS=1")

# The Python scripts (figures, run readers, the snapshots read by VTK), through Debian's python3
# (numpy, matplotlib, pytest, vtk9).
add_test(NAME python_scripts
         COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider ${PROJECT_SOURCE_DIR}/python/tests)
if(CREEPDEM_BUILD_PYTHON)
  set(python_module_environment "CREEPDEM_PYTHON_MODULE=built;PYTHONPATH=$<TARGET_FILE_DIR:creepdem_python>")
  add_dependencies(creepdem_tests creepdem_python)
endif()
set_tests_properties(python_scripts PROPERTIES
                     ENVIRONMENT "CREEPDEM_CLI=$<TARGET_FILE:creepdem_cli>;${python_module_environment}" TIMEOUT 300)

# The documents: wording, sizes, links, licence (git and Debian's python3 with pytest).
add_test(NAME documents
         COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider ${PROJECT_SOURCE_DIR}/tests/documents)
set_tests_properties(documents PROPERTIES TIMEOUT 120 ENVIRONMENT "CREEPDEM_CLI=$<TARGET_FILE:creepdem_cli>")

# The install step, into a prefix of its own (the Debian package in a clean root: scripts/check-package).
if(CREEPDEM_BUILD_PYTHON)
  add_test(NAME install_tree
           COMMAND ${CMAKE_COMMAND} -DBUILD=${PROJECT_BINARY_DIR} -DPREFIX=${PROJECT_BINARY_DIR}/install-check
                   -DPYTHON=${Python3_EXECUTABLE} -P ${CMAKE_CURRENT_SOURCE_DIR}/install_tree.cmake)
  set_tests_properties(install_tree PROPERTIES TIMEOUT 120)
endif()

# The library's layers point one way (Debian's python3 with pytest).
add_test(NAME architecture
         COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider ${PROJECT_SOURCE_DIR}/tests/architecture)
