seed: 6
object:
  file: objects/names_a_file.yaml
