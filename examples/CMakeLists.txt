find_package(nlohmann_json 3 REQUIRED)  # summary.json: a well-kept, header-only JSON library from Debian
# network.png: cairo rasterises (anti-aliased) and encodes PNG, better than code of ours would
find_package(PkgConfig REQUIRED)
pkg_check_modules(cairo REQUIRED IMPORTED_TARGET cairo)

add_executable(gouge-shear gouge_shear.cpp)
target_include_directories(gouge-shear PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})  # shear/
target_link_libraries(gouge-shear PRIVATE gouge::gouge gouge_project_options nlohmann_json::nlohmann_json PkgConfig::cairo gouge_program_options)
install(TARGETS gouge-shear RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

add_executable(gouge-rolling-work gouge_rolling_work.cpp)
target_link_libraries(gouge-rolling-work PRIVATE gouge::gouge gouge_project_options gouge_program_options)
install(TARGETS gouge-rolling-work RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

add_executable(gouge-reproduce gouge_reproduce.cpp)
target_link_libraries(gouge-reproduce PRIVATE gouge::gouge gouge_project_options nlohmann_json::nlohmann_json gouge_program_options)
install(TARGETS gouge-reproduce RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

add_executable(gouge-fc2d gouge_fc2d.cpp)
target_include_directories(gouge-fc2d PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})  # common/
target_link_libraries(gouge-fc2d PRIVATE gouge::gouge gouge_project_options nlohmann_json::nlohmann_json gouge_program_options)
install(TARGETS gouge-fc2d RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
