seed: 5
object:
  file: objects/bad_values.yaml
