import sys, numpy as np
from simulate.robots import load_robot
from simulate.sweep import long_run
from simulate.noise import MeasurementNoise
from simulate.gains import robot_defaults
from runtime.concurrent_gains import default_bounds
r = load_robot("planar3")
d = robot_defaults(r, 1e-3, velocity_noise=1e-2)
mass, com = (None if sys.argv[1] == "auto" else float(sys.argv[1])), float(sys.argv[3])
b = default_bounds(r.theta_nominal, r.param_names, r.actuators, d["rule"]["torque_scale"], None, None,
                   d["rule"]["gravity_scale"], d["rule"]["tip_lever"], 9.81, None if mass is None else {"mass_max": mass}, com=com)
out = long_run(r, MeasurementNoise(q=1e-4, qd=1e-2, seed=1), duration=float(sys.argv[2]), window=600.0,
               options={"theta_bounds": b["theta_bounds"]}, rule={"velocity_noise": 1e-2})
print("mass", sys.argv[1], "com", com, "theta", np.round(out["theta"], 2), "e", [f"{e:.2g}" for e in out["e"]], flush=True)
