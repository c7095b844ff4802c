# libFuzzer harnesses, one per loader (RUMMAGE_BUILD_FUZZERS, set by the asan preset with clang-16). Seed corpora
# come from models/ and benchmark/suites/ (scripts/fuzz.sh); docs/fuzzing.md says how to run them long.
set(rummage_fuzzers catalog prior training container suite domain results_line urdf object_asset demo mujoco_options
    selection slurm video_flags)
foreach(name ${rummage_fuzzers})
  add_executable(${name}_fuzzer ${name}_fuzzer.cc)
  target_link_libraries(${name}_fuzzer PRIVATE rummage::bench_runner rummage::shelf_sim rummage::mujoco rummage::pr2_demo)
  target_link_options(${name}_fuzzer PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(${name}_fuzzer PRIVATE RUMMAGE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()
# The video flags live in the program's own sources (cli/video_args.cc), which this harness compiles in.
target_sources(video_flags_fuzzer PRIVATE ${PROJECT_SOURCE_DIR}/cli/video_args.cc)
target_link_libraries(video_flags_fuzzer PRIVATE rummage::video CLI11::CLI11)
list(TRANSFORM rummage_fuzzers APPEND _fuzzer)
add_custom_target(all_fuzzers DEPENDS ${rummage_fuzzers})
