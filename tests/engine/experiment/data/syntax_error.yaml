seed: 1
world:
  substeps: 2
   solver_iterations: 10
