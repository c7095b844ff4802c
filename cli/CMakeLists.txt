add_executable(rummage
  main.cc
  command_common.cc
  command_prior.cc
  command_posterior.cc
  command_query.cc
  command_demo.cc
  command_bench.cc
  command_audit.cc
  command_urdf.cc
  command_scene.cc
  command_episode.cc
  video_args.cc
  sampler_args.cc
  python_policies.cc)
target_link_libraries(rummage PRIVATE rummage::inference rummage::reports rummage::bench_runner rummage::shelf_sim rummage::mujoco rummage::video rummage::media rummage::pr2_demo CLI11::CLI11 fmt::fmt Threads::Threads)
target_compile_features(rummage PRIVATE cxx_std_20)
rummage_set_warnings(rummage)
if(TARGET rummage_python_policy)
  target_link_libraries(rummage PRIVATE rummage_python_policy pybind11::embed)
  target_compile_definitions(rummage PRIVATE RUMMAGE_WITH_PYTHON
    RUMMAGE_PYTHON_DIR="${RUMMAGE_PYTHON_DIR}"
    RUMMAGE_PYTHON_BUILD_DIR="${PROJECT_BINARY_DIR}/${RUMMAGE_PYTHON_DIR}"
    RUMMAGE_BUILD_BIN_DIR="${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
endif()
install(TARGETS rummage RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
