# The Python module `gouge` (pybind11, Debian's pybind11-dev): built into ${PROJECT_BINARY_DIR}/python,
# importable with PYTHONPATH set there, and installed into lib/python3.X/dist-packages of the prefix.
# Debian's interpreter, whose python3-numpy the module and its tests use (the first python3 on PATH may be another)
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
set(PYTHON_EXECUTABLE ${Python3_EXECUTABLE})
find_package(pybind11 2.6 CONFIG REQUIRED)
pybind11_add_module(gouge_python NO_EXTRAS gouge_module.cpp)  # NO_EXTRAS: no LTO (a long serial link)
set_target_properties(gouge_python PROPERTIES OUTPUT_NAME gouge LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python)
target_link_libraries(gouge_python PRIVATE gouge::gouge gouge_project_options)
target_include_directories(gouge_python PRIVATE ${PROJECT_SOURCE_DIR}/examples)  # common/polygon_sides.hpp
# the site directory Debian's interpreter searches under a prefix (e.g. /usr/local/lib/python3.11/dist-packages)
install(TARGETS gouge_python LIBRARY DESTINATION lib/python3.${Python3_VERSION_MINOR}/dist-packages)
set(GOUGE_PYTHON_INTERPRETER ${Python3_EXECUTABLE} CACHE INTERNAL "the interpreter of the Python module and its tests")
