# inference/: the Sec. III model.
rummage_test_program(rummage_inference_tests
  catalog_test.cc
  composition_prior_test.cc
  prior_fit_test.cc
  mcmc_diagnostics_test.cc
  posterior_sampler_test.cc
  unobserved_space_test.cc
  packing_test.cc
  contents_estimate_test.cc)
