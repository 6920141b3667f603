"""Earth radiation pressure against SRP over an orbit, for the bundled GNSS box-wing at GNSS altitude (20 200 km) and
for the same box-wing in a 500 km low orbit: a picture of the radial acceleration of each.

    python examples/erp_orbit.py [OUT.png]

The spacecraft is yaw-steered (+Z_B to the Earth, the Sun in its X-Z half-plane): each point of a circular orbit whose
plane is at `BETA_DEG` from the Sun is an EPS angle, cos(eps) = -cos(beta) cos(u) (u the orbit angle from noon). The
SRP (`pixsrp eps`) and the ERP (`pixsrp erp --eps-step`, a uniform Earth of albedo 0.3 and 239 W/m^2) come from
their EPS tables, evaluated by pixsrp.Lookup and linearly in EPS; the SRP is off in the Earth's shadow (a cylinder).
It prints each orbit's mean radial accelerations and writes the picture (docs/images/erp_orbit.png in the docs).
"""

import os
import sys
import tempfile
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import pixsrp  # noqa: E402

quick = os.environ.get("PIXSRP_EXAMPLE_QUICK") == "1"
BETA_DEG = 20.0
R_EARTH = 6378.137e3
models = Path(__file__).resolve().parent.parent / "models"
out_png = sys.argv[1] if len(sys.argv) > 1 else "erp_orbit.png"
pitch = "8cm" if quick else "2cm"
step = 15 if quick else 2
model = pixsrp.Model(models / "gnss_boxwing.yaml")
work = Path(tempfile.mkdtemp())
srp = model.eps(step_deg=step, pitch=pitch)
srp.write(work / "srp.csv")
srp_lookup = pixsrp.Lookup(work / "srp.csv")
eps_nodes = np.arange(0.0, 180.0 + 1e-9, step)

fig, axes = plt.subplots(1, 2, figsize=(11, 4), sharey=False)
for ax, altitude_km in zip(axes, (20200.0, 500.0)):
    erp = [model.erp(altitude_km, pixsrp.sun_from_eps(e), pitch=pitch) for e in eps_nodes]
    u = np.radians(np.linspace(0.0, 360.0, 361))
    beta = np.radians(BETA_DEG)
    eps = np.degrees(np.arccos(-np.cos(beta) * np.cos(u)))
    r = R_EARTH + altitude_km * 1e3
    # The Earth's shadow (a cylinder): the Sun behind the Earth, within R of the Earth-Sun line.
    in_shadow = (eps < 90.0) & (r * np.sin(np.radians(eps)) < R_EARTH)
    radial = lambda a: -np.asarray(a)[..., 2]  # +Z_B points to the Earth: radial (outward) is -z
    a_srp = radial(srp_lookup.at_eps(eps, distance_au=1.0)["accel_mps2"]) * ~in_shadow
    a_alb = np.interp(eps, eps_nodes, [radial(e["parts"]["albedo"]["accel_mps2"]) for e in erp])
    a_ir = np.interp(eps, eps_nodes, [radial(e["parts"]["ir"]["accel_mps2"]) for e in erp])
    deg = np.degrees(u)
    ax.plot(deg, a_srp * 1e9, label="SRP")
    ax.plot(deg, a_alb * 1e9, label="ERP: albedo")
    ax.plot(deg, a_ir * 1e9, label="ERP: infrared")
    ax.plot(deg, (a_alb + a_ir) * 1e9, "k--", label="ERP total")
    ax.set_title(f"box-wing at {altitude_km:.0f} km, beta {BETA_DEG:.0f} deg")
    ax.set_xlabel("orbit angle from noon [deg]")
    ax.set_ylabel("radial acceleration [nm/s^2]")
    ax.grid(alpha=0.3)
    print(f"{altitude_km:.0f} km: mean radial SRP {a_srp.mean() * 1e9:.2f} nm/s^2, ERP albedo {a_alb.mean() * 1e9:.2f}, "
          f"infrared {a_ir.mean() * 1e9:.2f}, total ERP {(a_alb + a_ir).mean() * 1e9:.2f} nm/s^2")
axes[0].legend()
fig.tight_layout()
fig.savefig(out_png, dpi=110)
print(f"wrote {out_png}")
