# The object file is found relative to this file's folder, through "..".
seed: 4
object:
  file: ../objects/square.yaml
  name: square_from_sub
