name: bad
notes: the base link does not exist
urdf: ../urdf/merged_fixed.urdf
base_link: world
