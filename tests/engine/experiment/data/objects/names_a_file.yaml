file: square.yaml
name: nested
