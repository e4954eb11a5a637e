import numpy as np, importlib.util
from simulate.robots import load_robot
from simulate.gains import robot_defaults
spec = importlib.util.spec_from_file_location("oldg", "/tmp/limits_before/runtime/concurrent_gains.py")
old = importlib.util.module_from_spec(spec); spec.loader.exec_module(old)
r = load_robot("planar3"); d = robot_defaults(r, 1e-3, velocity_noise=1e-2)
ob = old.default_bounds(r.theta_nominal, r.param_names, r.actuators, d["rule"]["torque_scale"])
for n, t, a, b, c, e in zip(r.param_names, r.theta_nominal, *ob["theta_bounds"], *d["theta_bounds"]):
    print(f"{n:6s} {t:8.3f} old [{a:7.3f},{b:7.3f}] new [{c:7.3f},{e:7.3f}]")
print("p old", np.round(ob["p_bounds"][1],1), "new", np.round(d["p_bounds"][1],1))
