# A downstream research project: an inclined-plane flow written against the installed gouge package.
cmake_minimum_required(VERSION 3.25)
project(gouge_inclined_plane LANGUAGES CXX)
find_package(gouge 0.1 REQUIRED)
find_package(CLI11 2 REQUIRED)  # command-line options (Debian's libcli11-dev)
add_executable(inclined-plane inclined_plane.cpp)
target_link_libraries(inclined-plane PRIVATE gouge::gouge CLI11::CLI11)
target_compile_options(inclined-plane PRIVATE -Wall -Wextra -Wpedantic -Werror)
