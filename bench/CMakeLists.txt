# Google Benchmark programs (speed targets live here, not in unit tests).
find_package(benchmark REQUIRED)
add_executable(bench_localization bench_localization.cpp)
target_link_libraries(bench_localization PRIVATE lodestone_core lodestone_flags benchmark::benchmark)
add_executable(bench_protocols bench_protocols.cpp)
target_link_libraries(bench_protocols PRIVATE lodestone_core lodestone_flags benchmark::benchmark)
