# The Python module `creepdem` (pybind11), built into build/python/: PYTHONPATH=build/python.
pybind11_add_module(creepdem_python MODULE NO_EXTRAS creepdem_module.cpp)
set_target_properties(creepdem_python PROPERTIES OUTPUT_NAME creepdem
                                                 LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python)
target_link_libraries(creepdem_python PRIVATE creepdem_pic creepdem_warnings)
