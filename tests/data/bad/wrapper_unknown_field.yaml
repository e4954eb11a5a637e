name: bad
notes: convention is a DH field, not a wrapper field
urdf: ../urdf/merged_fixed.urdf
convention: standard
