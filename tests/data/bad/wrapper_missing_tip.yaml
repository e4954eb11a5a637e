name: bad
notes: the tip link does not exist
urdf: ../urdf/merged_fixed.urdf
tip_link: flange
