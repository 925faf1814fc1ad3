# A downstream project that uses the installed gouge package.
cmake_minimum_required(VERSION 3.25)
project(gouge_consumer LANGUAGES CXX)
find_package(gouge 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE gouge::gouge)
# the README's example program, extracted by run.sh
add_executable(readme-example ${README_EXAMPLE})
target_link_libraries(readme-example PRIVATE gouge::gouge)
foreach(t consumer readme-example)
  target_compile_options(${t} PRIVATE -Wall -Wextra -Wpedantic -Werror)
endforeach()
