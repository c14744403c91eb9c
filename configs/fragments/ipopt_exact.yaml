# Shared solver settings for the small example problems (an include-only fragment: it is not a
# task on its own). Exact Hessian; tight tolerances so objectives match the known answers.
solver:
  type: ipopt
  hessian: exact            # exact second derivatives (collocation only)
  tolerance: 1.0e-10        # Ipopt tol (scaled NLP error)
  constraint_tolerance: 1.0e-10
  bound_relax_factor: 0.0   # keep bounds exact (known answers sit on bounds)
  max_iterations: 3000
