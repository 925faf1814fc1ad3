# Benchmarks: their own executables; results are committed as CSV under results/.
add_executable(gouge-bench-shear-step bench_shear_step.cpp)
target_link_libraries(gouge-bench-shear-step PRIVATE gouge::gouge gouge_project_options)
