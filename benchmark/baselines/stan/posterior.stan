// The posterior `rummage posterior` samples (inference/posterior_sampler.h): a logistic-normal prior over a
// container's composition, eta ~ N(mu, Sigma) in the T-1 log-ratios against the reference type, and the observed
// counts multinomial in theta = softmax([eta, 0]).
data {
  int<lower=2> T;
  vector[T - 1] mu;
  cov_matrix[T - 1] sigma;
  int<lower=0> counts[T];  // Stan 2.21 (Debian 12) spells arrays so
}
parameters {
  vector[T - 1] eta;
}
transformed parameters {
  simplex[T] theta = softmax(append_row(eta, 0));
}
model {
  eta ~ multi_normal(mu, sigma);
  counts ~ multinomial(theta);
}
