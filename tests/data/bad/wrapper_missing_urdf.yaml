name: bad
notes: the URDF file does not exist
urdf: nothere.urdf
