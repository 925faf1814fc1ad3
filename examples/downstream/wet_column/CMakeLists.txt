# A downstream research project with a contact law of its own (capillary_coulomb.hpp), written against the
# installed gouge package: the law's tests and a wet column that stands where a dry one collapses.
cmake_minimum_required(VERSION 3.25)
project(gouge_wet_column LANGUAGES CXX)
find_package(gouge 0.1 REQUIRED)
find_package(CLI11 2 REQUIRED)     # command-line options (Debian's libcli11-dev)
find_package(Catch2 2.13 REQUIRED) # the law's tests (Debian's catch2)
add_executable(wet-column wet_column.cpp)
target_link_libraries(wet-column PRIVATE gouge::gouge CLI11::CLI11)
add_executable(test-capillary-coulomb test_capillary_coulomb.cpp)
target_link_libraries(test-capillary-coulomb PRIVATE gouge::gouge Catch2::Catch2)
foreach(t wet-column test-capillary-coulomb)
  target_compile_options(${t} PRIVATE -Wall -Wextra -Wpedantic -Werror)
endforeach()
