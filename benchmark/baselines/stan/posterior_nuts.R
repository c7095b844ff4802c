# Stan NUTS on the posterior of `rummage posterior` (posterior.stan), for the ESS-per-second comparison in
# scripts/posterior_vs_stan.sh. Needs Debian's r-cran-rstan (not a Rummage dependency).
# Usage: Rscript posterior_nuts.R PRIOR.json COUNTS(e.g. cup=3,can=1) DRAWS_PER_CHAIN CHAINS OUT.csv MODEL.rds
args <- commandArgs(trailingOnly = TRUE)
suppressPackageStartupMessages(library(rstan))
read_prior <- function(path) {
  # The prior file is JSON written by rummage; R's base has no JSON reader, so python3 flattens it.
  lines <- system2("python3", c("-c", shQuote(paste0(
    "import json,sys; p=json.load(open(sys.argv[1])); print(' '.join(p['types']));",
    "print(' '.join(map(str,p['mu']))); print(' '.join(str(x) for r in p['sigma'] for x in r))")), shQuote(path)),
    stdout = TRUE)
  list(types = strsplit(lines[1], " ")[[1]], mu = as.numeric(strsplit(lines[2], " ")[[1]]),
       sigma = as.numeric(strsplit(lines[3], " ")[[1]]))
}
p <- read_prior(args[1])
T <- length(p$types)
counts <- rep(0L, T)
for (kv in strsplit(strsplit(args[2], ",")[[1]], "=")) counts[match(kv[1], p$types)] <- as.integer(kv[2])
draws <- as.integer(args[3]); chains <- as.integer(args[4])
model <- if (file.exists(args[6])) readRDS(args[6]) else {
  m <- stan_model(file.path(dirname(sub("--file=", "", grep("--file=", commandArgs(), value = TRUE))), "posterior.stan"))
  saveRDS(m, args[6]); m
}
start <- Sys.time()
fit <- sampling(model, data = list(T = T, mu = p$mu, sigma = matrix(p$sigma, T - 1, T - 1), counts = counts),
                chains = chains, cores = chains, iter = 1000 + draws, warmup = 1000, seed = 1, refresh = 0)
theta <- extract(fit, "theta", permuted = FALSE)  # iterations x chains x T
out <- do.call(rbind, lapply(seq_len(dim(theta)[2]), function(k) cbind(chain = k, theta[, k, ])))
write.csv(out, args[5], row.names = FALSE)
elapsed <- get_elapsed_time(fit)
cat(sprintf("stan sampling seconds (warmup + sampling, longest chain): %.3f\n", max(rowSums(elapsed))))
