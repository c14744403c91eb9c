# Cost of transport against walking speed (issue 12, item 7), 3-D full-body model: the walk with
# its mean speed prescribed (walk_speed.yaml), 3 .. 9 km/h (0.833 .. 2.5 m/s), by an
# average_rate constraint on the pelvis forward position; the half-cycle time stays free.
# Warm starts run along the speed from the point nearest the free walk's speed (chain_from).
# Ralston (1976) measured a U-shaped curve with its minimum near 80 m/min (4.8 km/h).
# The planar model's sweep is speed_sweep_planar.yaml.
#   dynopt sweep configs/walk/speed_sweep.yaml
task: walk_speed.yaml
output: results/walk/speed_sweep
jobs: 2
axes:
  - key: problem.endpoint_constraints[1].value
    values: [0.8333, 1.1111, 1.3889, 1.6667, 1.9444, 2.2222, 2.5]
    label: speed (m/s)
    chain_from: 1.3889
post:
  command: ["{dynopt}", walk, metrics, "{dir}"]
  creates: walk_metrics.json
metrics:
  - walk_metrics.json:speed_m_per_min
  - walk_metrics.json:cost_of_transport_J_per_kg_m
  - walk_metrics.json:metabolic_rate_W_per_kg
  - walk_metrics.json:stance_fraction
  - walk_metrics.json:cadence_steps_per_min
  - walk_metrics.json:stride_length_m
plots:
  - y: walk_metrics.json:cost_of_transport_J_per_kg_m
    label: cost of transport (J/(kg m))
    mark_min: true
