# Periodic jaw cycle (speech extension of Pandy & Anderson 2000, Phonetica 57:219-228, last
# section; task definition: ../shared/docs/jaw_hyoid_parameters.md section 5).
#
# One cycle of period T = 1/f of the jaw-hyoid model (configs/models/jaw_hyoid.yaml, 4 dof,
# 17 muscles): closed at t = 0 (lower incisor within c0 = 1.5 mm of occlusion), opened by at
# least A at t = T/2, every state periodic (coordinates, speeds, activations, tendon forces),
# minimising the muscles' metabolic energy per cycle, J = integral of plant output
# `metabolic_rate` (W) over the cycle (J per cycle ~ J per syllable). (Tendon forces are
# states, and periodic, only with elastic tendons; see plant.rigid_tendons below.)
#
#   f: problem.time.final = 1/f              (default 0.2 s: f = 5 Hz)
#   A: problem.point_constraints[1].amplitude (default 0.010 m)
#   c0: problem.point_constraints[*].clearance (0.0015 m)
#
#   dynopt run configs/speech/jaw_cycle.yaml -o results/jaw_5hz
#   dynopt run configs/speech/jaw_cycle.yaml --set problem.time.final=0.125 \
#       --set problem.point_constraints[1].amplitude=0.015 -o results/jaw_8hz_15mm
#   dynopt speech metrics results/jaw_5hz     # energy/s, heat terms, bursts, paths
#
# Basal heat: the cost is net muscle energy (Bhargava et al. 2004 model of the model file; no
# whole-body basal rate: the model's basal_rate is 0). The Umberger 2003 model is
# `--set plant.metabolic_model=umberger2003`. The 1 W/kg muscle heat floor is a constant power
# and is added in post-processing (speech_metrics.json: energy.with_floor); adding it to the
# cost would not change the optimal cycle at a given f. See speech/README.md.
name: jaw_cycle
plant:
  type: musculoskeletal
  model: ../models/jaw_hyoid.yaml
  # Rigid tendons (tendon at its slack length, no tendon-force states): the doc's choice for the
  # jaw (section 4: "rigid tendons are acceptable because l_ts/l_opt <= about 3"; ArtiSynth's
  # Peck muscles have inextensible tendons). 25 states instead of 42; the energies are a median
  # 3 % above the elastic-tendon model's (speech/README.md, "Tendons"). The elastic model, with
  # its own guess and tendon-force bounds: jaw_cycle_elastic.yaml.
  rigid_tendons: ["*"]
problem:
  time: {initial: 0.0, final: 0.2}
  bounds:
    # speed bounds (the model's default is +-50): generous for speech (peak incisor speed at
    # 10 Hz and 15 mm is about 0.5 m/s, i.e. ~6 rad/s), tight enough to scale the NLP well
    "v/jaw_opening": [-20.0, 20.0]
    "v/condyle_translation": [-0.3, 0.3]
    "v/hyoid_*": [-0.3, 0.3]
  guess:
    # a converged 5 Hz, 10 mm cycle (interpolated in normalised time, so it fits any f): the
    # solution.sto dynopt wrote for this task, regenerated with
    #   dynopt run configs/speech/jaw_cycle.yaml -o R && cp R/solution.sto configs/speech/jaw_cycle_guess.sto
    file: jaw_cycle_guess.sto
  costs:
    - {name: energy, type: plant_output, output: metabolic_rate}
  endpoint_constraints:
    - {name: periodic, type: periodic, states: ["*"]}
  point_constraints:
    # closed at t = 0: d(0) = y_closed - y_incisor(0) <= c0
    - {name: closed, type: incisor_opening, mode: closed, at: 0.0, clearance: 0.0015}
    # open at t = T/2: d(T/2) >= c0 + A
    - {name: open, type: incisor_opening, mode: open, at: 0.5, clearance: 0.0015, amplitude: 0.010}
# Trapezoidal collocation, 20 intervals (h = T/20: 5 ms at 10 Hz, 50 ms at 1 Hz), excitations
# at every mesh point. The plant has no exact Hessian: limited-memory BFGS.
transcription: {type: trapezoidal, intervals: 20}
solver:
  type: ipopt
  hessian: limited_memory
  max_iterations: 3000
  # L-BFGS creeps on this objective: in the tail the dual infeasibility wanders between 1e-3
  # and 1 from one iteration to the next while the objective changes by < 1e-5 J per iteration.
  # Stop when the objective changes by < 1e-5 J in each of 10 iterations with the constraints
  # met to 1e-6 and complementarity to 1e-4 ("converged_acceptable"); the scaled overall error
  # need only be <= 1 (with 1e-2 the sweep took 120 s instead of 64 s and its energies differ
  # by a median 0.4 %, the non-convexity spread: speech/README.md, "Convergence").
  tolerance: 1.0e-4
  acceptable_tolerance: 1.0
  # L-BFGS history 3 with the low-rank update inside the factorised KKT matrix ("extended"):
  # ~8 ms per iteration against ~19 ms for history 6 with Sherman-Morrison (MUMPS factorisation
  # dominates), at about the same iteration counts (speech/README.md, "Solver settings").
  limited_memory_max_history: 3
  ipopt:
    limited_memory_aug_solver: extended
    # the guess (and, in a sweep, the neighbour's solution) is a solved cycle: keep it where it
    # is instead of pushing it 1 % into the interior of every bound (Ipopt's default 1e-2
    # moves it to infeasibility ~2 and costs ~500 iterations to recover)
    bound_push: 1.0e-8
    bound_frac: 1.0e-8
    acceptable_iter: 10
    acceptable_obj_change_tol: 1.0e-5
    acceptable_constr_viol_tol: 1.0e-6
    acceptable_compl_inf_tol: 1.0e-4
