# The object comes from a file; the keys beside `file:` override it.
seed: 3
object:
  file: objects/ridge_ball.yaml
  mass_kg: 0.05
  X_WO: {x_m: 0.0, y_m: 0.07, theta_deg: 0.0}
