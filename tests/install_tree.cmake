# `cmake --install` into a fresh prefix puts every piece where it belongs, and the installed
# executable and Python pieces run from there.
#   cmake -DBUILD=<build folder> -DPREFIX=<empty folder> -DPYTHON=<python3> -P install_tree.cmake
file(REMOVE_RECURSE ${PREFIX})
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD} --prefix ${PREFIX} OUTPUT_QUIET RESULT_VARIABLE failed)
if(failed)
  message(FATAL_ERROR "cmake --install failed")
endif()
file(GLOB site LIST_DIRECTORIES true ${PREFIX}/lib/python3*/dist-packages)
file(GLOB module ${site}/creepdem*.so)
foreach(piece bin/creepdem bin/creepdem-report bin/creepdem-plot share/doc/creepdem/examples/small_generate.toml
              share/doc/creepdem/guide.md share/doc/creepdem/keys.md share/doc/creepdem/figures
              share/doc/creepdem/copyright)
  if(NOT EXISTS ${PREFIX}/${piece})
    message(FATAL_ERROR "not installed: ${piece}")
  endif()
endforeach()
if(NOT module OR NOT EXISTS ${site}/creepdem_results.py OR NOT EXISTS ${site}/creepdem_report.py)
  message(FATAL_ERROR "the Python module and scripts are not in ${PREFIX}/lib/python3.X/dist-packages")
endif()
execute_process(COMMAND ${PREFIX}/bin/creepdem --version OUTPUT_VARIABLE version RESULT_VARIABLE failed)
if(failed OR NOT version MATCHES "^creepdem [0-9]+\\.[0-9]+\\.[0-9]+ \\(commit [0-9a-f]+|unknown\\)")
  message(FATAL_ERROR "installed creepdem --version: '${version}'")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${site} ${PYTHON} -c
                        "import creepdem, creepdem_report, plot_kwok2010; assert creepdem.__license__ == 'MIT'; print(creepdem.__version__)"
                OUTPUT_VARIABLE python_version OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE failed)
if(failed OR NOT version MATCHES "${python_version}")
  message(FATAL_ERROR "the installed Python pieces do not import: '${python_version}'")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${site} ${PREFIX}/bin/creepdem-report --help
                OUTPUT_QUIET RESULT_VARIABLE failed)
if(failed)
  message(FATAL_ERROR "installed creepdem-report --help failed")
endif()
