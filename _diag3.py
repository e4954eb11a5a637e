import sys, numpy as np
from simulate.robots import load_robot
from simulate.gains import controller_options
from simulate import sweep as sw, fastloop
r = load_robot("panda"); acts = (2,)*7
import dataclasses; r = dataclasses.replace(r, actuators=acts)
rng = np.random.default_rng(0); traj = sw.random_reference(r, rng)
pkg = fastloop.package_for(r.name, acts)
for label, over in (("new", {}), ("u87", {"u_max": [87.0]*8 + [12.0]*6})):
    opts = controller_options(r, 1e-3, acts, over=over)
    ctrl = fastloop.make_controller(pkg, r, acts, 0.7 * r.theta_nominal, 1e-3, **opts)
    q0, _, _ = traj(0.0); x0 = np.concatenate([q0, np.zeros(7)])
    blocks = list(range(500, 10001, 500))
    res = fastloop.run(pkg, ctrl, traj, [], 10.0, 1e-3, 2, x0=x0, theta_true=r.theta_nominal, blocks=blocks)
    print(label, "e_max j3 per 0.5 s:", " ".join(f"{e[2]:.1e}" for e in res.e_max))
    ua = np.asarray(res.u_abs); print("  u_abs shape", ua.shape, np.round(ua if ua.ndim==1 else ua.max(0),1))
