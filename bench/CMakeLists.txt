find_package(benchmark REQUIRED)
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(source ${sources})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE shearbox_scenarios benchmark::benchmark)
  shearbox_warnings(${name})
endforeach()

# The suite checks only that the benchmark programs run on a tiny input and that the output does
# not depend on the number of threads; no timing is tested (docs/performance.md has the figures).
add_test(NAME bench_engine_smoke
         COMMAND engine_bench --benchmark_min_time=0.01)
set_tests_properties(bench_engine_smoke PROPERTIES ENVIRONMENT "SHEARBOX_BENCH_GRAINS=300" TIMEOUT 300 LABELS bench)
add_test(NAME bench_output_smoke COMMAND output_bench --benchmark_min_time=0.01)
set_tests_properties(bench_output_smoke PROPERTIES ENVIRONMENT "SHEARBOX_BENCH_GRAINS=300" TIMEOUT 300 LABELS bench)
add_test(NAME bench_scaling_smoke COMMAND scaling 300 5 5)
add_test(NAME bench_scaling_smoke_explicit COMMAND scaling 300 5 5 explicit)
set_tests_properties(bench_scaling_smoke_explicit PROPERTIES TIMEOUT 300 LABELS bench)
set_tests_properties(bench_scaling_smoke PROPERTIES TIMEOUT 300 LABELS bench)
add_test(NAME bench_threads_identical
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/threads_identical.sh $<TARGET_FILE:shearbox>)
set_tests_properties(bench_threads_identical PROPERTIES TIMEOUT 600 LABELS bench)
# The count behind docs/performance.md's bound on single precision: fails if a kernel is missing.
add_test(NAME bench_instruction_mix
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/instruction_mix.py $<TARGET_FILE:shearbox_engine>
                 explicit_pairs_fused_avx2 sweep_pairs_avx2)
set_tests_properties(bench_instruction_mix PROPERTIES TIMEOUT 120 LABELS bench)
# The software prefetches of the passes over long lists, which no result depends on: fails if the
# compiler has dropped them.
add_test(NAME bench_kernels_prefetch
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/prefetch_check.py $<TARGET_FILE:shearbox_engine>)
set_tests_properties(bench_kernels_prefetch PROPERTIES TIMEOUT 120 LABELS bench)
