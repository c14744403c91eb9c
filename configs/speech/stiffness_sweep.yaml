# Passive-stiffness study (issue 15): the rate sweep (rate_sweep.yaml: f = 1..10 Hz x A = 5, 10,
# 15 mm) with multi-start per point, run once per scale of the closers' passive fibre force
# (temporalis anterior / middle / posterior, masseter superficial / deep, medial pterygoid;
# plant option passive_scaling, a factor on their De Groote passive curve, dimensionless):
#
#   dynopt sweep configs/speech/stiffness_sweep.yaml                                # 1x
#   for k in 0.5 0.25 0.1; do
#     dynopt sweep configs/speech/stiffness_sweep.yaml --set plant.passive_scaling.factor=$k \
#         -o results/speech/stiffness/k$k
#   done
#   (each run ends with dynopt speech rate-map on its folder: energy_map.svg, rate_map.json)
#
# Each point is solved from five starts (engine/sweep/sweep.hpp, "Multi-start"): the chain
# warm start of rate_sweep.yaml, the chain run back the other way (warm start from the point
# above / below), the task's guess, and two seeded perturbations (10 % of each variable's
# excursion) of the better of the first and the guess; the point keeps the best converged
# objective and table.csv lists every start (status, objective, iterations) and the spread.
# See speech/README.md, "Robustness".
task: jaw_cycle.yaml
output: results/speech/stiffness/k1
jobs: 2
axes:
  # chain axis (warm starts run along it): f in Hz, passed to the task as T = 1/f
  - key: problem.time.final
    values: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]
    label: f (Hz)
    transform: reciprocal
    # the shipped guess is a 5 Hz cycle: chains run 5 -> 10 Hz and 4 -> 1 Hz, both seeded by it
    # (6 independent chains for the 2 cores instead of 3)
    chain_from: 5
  # opening A (m) beyond the 1.5 mm clearance, peak-to-peak at the lower incisor
  - key: problem.point_constraints[1].amplitude
    values: [0.005, 0.010, 0.015]
    label: A (m)
set:
  plant.passive_scaling.muscles: '["temporalis_*", "masseter_*", "medial_pterygoid"]'
  plant.passive_scaling.factor: 1.0
starts: {chains: both, guess: true, perturbed: 2, seed: 1}
post:
  command: ["{dynopt}", speech, metrics, "{dir}"]
  creates: speech_metrics.json
# once the table is written: the hypo/hyperspeech map (rate_map.json, energy_map.svg: energy per
# cycle over f and A, each A's minimum and each f's largest A within 1 W marked)
finish:
  command: ["{dynopt}", speech, rate-map, "{dir}", --budget, "1.0"]
metrics:
  - speech_metrics.json:energy.per_cycle_J
  - speech_metrics.json:energy.per_second_W
  - speech_metrics.json:energy.with_floor.per_cycle_J
  - speech_metrics.json:energy.with_floor.per_second_W
  - speech_metrics.json:energy.per_cycle_per_mm_J
  - speech_metrics.json:terms_J.activation_heat
  - speech_metrics.json:terms_J.maintenance_heat
  - speech_metrics.json:terms_J.shortening_heat
  - speech_metrics.json:terms_J.mechanical_work
  - speech_metrics.json:group_energy_J.closers
  - speech_metrics.json:group_energy_J.openers
  - speech_metrics.json:group_energy_J.hyoid
  - speech_metrics.json:excitation.peak
  - speech_metrics.json:excitation.peak_muscle
  - speech_metrics.json:bursts.openers.peak_drive
  - speech_metrics.json:bursts.openers.peak_phase
  - speech_metrics.json:bursts.closers.peak_drive
  - speech_metrics.json:bursts.closers.peak_phase
  - speech_metrics.json:bursts.closer_peak_lag
  - speech_metrics.json:paths.lower_incisor.opening_mm
  - speech_metrics.json:paths.lower_incisor.x_range_mm
  - speech_metrics.json:paths.lower_incisor.peak_speed_mm_s
  - speech_metrics.json:paths.hyoid.x_range_mm
  - speech_metrics.json:paths.hyoid.y_range_mm
  - speech_metrics.json:paths.condyle.x_range_mm
  - time.solve_wall_s
plots:
  - {y: "speech_metrics.json:energy.per_cycle_J", label: "metabolic energy per cycle (J)"}
  - {y: "speech_metrics.json:energy.per_second_W", label: "metabolic power (W)", mark_min: false}
  - {y: "speech_metrics.json:energy.with_floor.per_cycle_J", label: "energy per cycle incl. 1 W/kg muscle floor (J)"}
  - {y: "speech_metrics.json:bursts.openers.peak_drive", label: "opener peak drive (F0-weighted excitation)", mark_min: false}
