name: bad
convention: standard
notes: no joints
joints: []
