# Goddqrd rockEt, COPS 3.problem.bounds["v/pel0 problem "goddard" (Dolapopt_exact.yaml
plant: { type: goddard }       # CO (tf)
transcription: { type: hermite_simpson, intervals: 3937 }
output: { dir: results/godd }
