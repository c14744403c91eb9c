# jaw_cycle.yaml with the elastic-tendon muscles of the model file (the normalised tendon force
# of every muscle is a state, periodic like the others: 42 states instead of 25). Compare its
# energies with the rigid-tendon default (speech/README.md, "Tendons"):
#
#   dynopt run configs/speech/jaw_cycle_elastic.yaml -o results/jaw_5hz_elastic
#   sed 's/^task: jaw_cycle.yaml/task: jaw_cycle_elastic.yaml/' configs/speech/rate_sweep.yaml \
#       > configs/speech/rate_sweep_elastic.yaml
#   dynopt sweep configs/speech/rate_sweep_elastic.yaml -o results/speech/rate_sweep_elastic
#
# Start point: the converged 5 Hz, 10 mm elastic cycle, the solution.sto dynopt wrote for
#   dynopt run configs/speech/jaw_cycle_elastic.yaml -o R && cp R/solution.sto configs/speech/jaw_cycle_elastic_guess.sto
include: jaw_cycle.yaml
name: jaw_cycle_elastic
plant:
  rigid_tendons: []
problem:
  bounds:
    # normalised tendon forces (the model's default is [0, 5])
    "ft/*": [0.0, 2.0]
  guess:
    file: jaw_cycle_elastic_guess.sto
