rummage_library(inference
  catalog.cc
  composition_prior.cc
  prior_fit.cc
  posterior_mode.cc
  mcmc_diagnostics.cc
  posterior_sampler.cc
  container.cc
  unobserved_space.cc
  packing.cc
  reference_packer.cc
  contents_estimate.cc
  container_belief.cc)
target_link_libraries(rummage_inference
  PUBLIC rummage::core Eigen3::Eigen
  PRIVATE Ceres::ceres rummage_octomap Threads::Threads)
