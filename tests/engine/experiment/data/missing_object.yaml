seed: 1
object:
  file: objects/no_such_object.yaml
