# Google Benchmark micro-benchmarks of the inference core. Run with --benchmark_format=json for the record.
add_executable(rummage_micro_benchmarks
  posterior_benchmark.cc
  packing_benchmark.cc
  query_benchmark.cc
  mujoco_benchmark.cc
  video_benchmark.cc
  arm_benchmark.cc
  policy_benchmark.cc)
target_link_libraries(rummage_micro_benchmarks PRIVATE rummage::inference rummage::planners rummage::mujoco rummage::video rummage::shelf_sim benchmark::benchmark benchmark::benchmark_main)
target_compile_definitions(rummage_micro_benchmarks PRIVATE RUMMAGE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
rummage_set_warnings(rummage_micro_benchmarks)
