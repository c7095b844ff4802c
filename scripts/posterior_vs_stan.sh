#!/usr/bin/env bash
# `rummage posterior` against Stan NUTS on the same posterior, in ESS per second of the whole process, with the
# ESS Rummage reports computed for both (benchmark/baselines/stan/geyer_ess.py). Needs r-cran-rstan (Debian), which
# Rummage itself does not: this is a measurement, not a test.
# Usage: scripts/posterior_vs_stan.sh BUILD_BIN_DIR [SAMPLES] [STAN_DRAWS_PER_CHAIN] [STAN_CHAINS]
set -euo pipefail
bin="$1"; samples="${2:-1000000}"; stan_draws="${3:-50000}"; chains="${4:-2}"
here="$(cd "$(dirname "$0")/.." && pwd)"
work="$(mktemp -d)"; trap 'rm -rf "$work"' EXIT
observed="cup=3,can=1"
"$bin/rummage" prior fit --catalog "$here/models/objects/catalog.json" \
  --training "$here/models/training/kitchen-example.json" -o "$work/prior.json" >/dev/null
r_seconds=$( { /usr/bin/time -f "%e" "$bin/rummage" posterior --prior "$work/prior.json" --observed "$observed" \
  --samples "$samples" --json > "$work/rummage.json"; } 2>&1 )
r_ess=$(/usr/bin/python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['ess'])" "$work/rummage.json")
model="${STAN_MODEL_CACHE:-$HOME/.cache/rummage-posterior-stan.rds}"
mkdir -p "$(dirname "$model")"
[ -f "$model" ] || Rscript "$here/benchmark/baselines/stan/posterior_nuts.R" "$work/prior.json" "$observed" 100 1 \
  "$work/warm.csv" "$model" >/dev/null 2>&1  # compiles the model once; compilation is not timed
s_out=$( { /usr/bin/time -f "%e" Rscript "$here/benchmark/baselines/stan/posterior_nuts.R" "$work/prior.json" \
  "$observed" "$stan_draws" "$chains" "$work/stan.csv" "$model"; } 2>&1 )
s_seconds=$(tail -n 1 <<<"$s_out")
s_sampling=$(grep -o 'longest chain): [0-9.]*' <<<"$s_out" | grep -o '[0-9.]*$')
read -r s_ess s_n < <(/usr/bin/python3 "$here/benchmark/baselines/stan/geyer_ess.py" "$work/stan.csv")
/usr/bin/python3 - "$r_ess" "$r_seconds" "$samples" "$s_ess" "$s_seconds" "$s_sampling" "$s_n" <<'PY'
import sys
r_ess, r_s, r_n, s_ess, s_s, s_samp, s_n = map(float, sys.argv[1:])
print(f"rummage posterior: {r_n:.0f} samples, ESS {r_ess:.0f} in {r_s:.2f} s (whole process): {r_ess / r_s:,.0f} ESS/s")
print(f"Stan NUTS:         {s_n:.0f} draws, ESS {s_ess:.0f} in {s_s:.2f} s (whole process; sampling {s_samp:.2f} s): "
      f"{s_ess / s_s:,.0f} ESS/s ({s_ess / s_samp:,.0f} ESS/s of sampling)")
print(f"ratio, whole processes: {(r_ess / r_s) / (s_ess / s_s):.1f}x; against Stan's sampling alone: "
      f"{(r_ess / r_s) / (s_ess / s_samp):.1f}x")
PY
