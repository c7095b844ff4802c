# micro-benchmarks added below
