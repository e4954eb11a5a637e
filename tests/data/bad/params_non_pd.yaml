name: bad
convention: standard
notes: params form whose implied inertia about the COM is not positive semidefinite
joints:
  - type: revolute
    # m = 1, c = (1, 0, 0): about the origin Iyy must be at least m c_x^2 = 1
    params: [1.0, 1.0, 0, 0, 0.01, 0, 0.5, 0, 0, 1.01]
