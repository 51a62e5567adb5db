# Google Benchmark programs (see docs/performance.md).
add_executable(railcar_derivative_bench derivative_bench.cpp)
target_link_libraries(railcar_derivative_bench PRIVATE railcar_core term_reference_lib benchmark::benchmark)
target_compile_definitions(railcar_derivative_bench PRIVATE RAILCAR_ASSEMBLIES_DIR="${PROJECT_SOURCE_DIR}/assemblies")
