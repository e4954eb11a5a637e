name: bad
notes: the tip is above the base
urdf: ../urdf/merged_fixed.urdf
base_link: tip_mass
tip_link: link1
