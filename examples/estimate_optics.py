"""Estimate optical coefficients from accelerations, as an orbit-determination filter does, with pixsrp's partials.

    python examples/estimate_optics.py

"Observed" accelerations are traced from the bundled GNSS box-wing with two coefficients changed (the solar cells'
specular reflectance +25 %, the radiators' diffuse reflectance -30 %) over an EPS sweep. Starting from the nominal
model, a Gauss-Newton least-squares fit estimates four coefficients: at each iterate the sweep is traced again with
partials, giving the residuals and their exact Jacobian in one trace, and the least-squares step follows. It prints
each iteration and the recovered values against the truth.

Not every coefficient can be told apart by SRP. The example first prints how strongly each one shows in the sweep:
the MLI's diffuse reflectance not at all (an insulated blanket re-emits what it absorbs with the same Lambertian
recoil as diffuse reflection, so exchanging one for the other changes no force), and the cells' specular and diffuse
only in one combination (a Sun-tracking wing is always lit at normal incidence, where the force is along the normal
only). Those are held at their nominal values.
PIXSRP_EXAMPLE_QUICK=1 makes it coarse and fast.
"""

import os
from pathlib import Path

import numpy as np

import pixsrp

quick = os.environ.get("PIXSRP_EXAMPLE_QUICK") == "1"
models = Path(__file__).resolve().parent.parent / "models"
options = {"pitch": "5cm" if quick else "2cm", "bounces": 3}
step_deg = 15.0 if quick else 5.0

nominal = pixsrp.Model(models / "gnss_boxwing.yaml")
p0 = nominal.parameters
truth = {"cells.specular": 1.25 * p0["cells.specular"], "radiator.diffuse": 0.70 * p0["radiator.diffuse"]}
estimated = ["cells.specular", "radiator.specular", "radiator.diffuse", "mli.specular"]

# How each coefficient shows in the sweep: the norm of its acceleration partials over all angles.
columns = nominal.eps(step_deg, partials=True, **options).partials()
print("|d a / d p| over the sweep [m/s^2]:")
for name in p0:
    print(f"  {name:<30} {np.linalg.norm(columns[name]['accel_mps2']):.3e}")

# The observations: an EPS sweep of the changed spacecraft, 3 acceleration components per angle.
observed = nominal.with_parameters(truth).eps(step_deg, **options).accel_mps2.reshape(-1)

p = np.array([p0[name] for name in estimated])
print(f"estimating {', '.join(estimated)} from {observed.size} acceleration components ({step_deg:g} deg EPS sweep, "
      f"{options['pitch']} pixels, {options['bounces']} bounces)")
print(f"{'iter':>4} {'rms residual [m/s^2]':>22}  " + "  ".join(f"{n:>17}" for n in estimated))
for iteration in range(10):
    model = nominal.with_parameters(dict(zip(estimated, p)))
    table = model.eps(step_deg, partials=True, **options)
    residual = observed - table.accel_mps2.reshape(-1)
    columns = table.partials()
    jacobian = np.column_stack([columns[name]["accel_mps2"].reshape(-1) for name in estimated])
    rms = np.sqrt(np.mean(residual ** 2))
    print(f"{iteration:>4} {rms:>22.3e}  " + "  ".join(f"{v:>17.10f}" for v in p))
    # Converged when the residual is down to what the adaptive array resolves: on curved surfaces a square stands
    # or splits by how smoothly the force varies, so the traced force is piecewise in the coefficients at ~1e-8 of it.
    if iteration == 0:
        rms0 = rms
    elif rms < 1e-6 * rms0:
        break
    step, *_ = np.linalg.lstsq(jacobian, residual, rcond=None)
    p = p + step

print("recovered:")
for name, value in zip(estimated, p):
    want = truth.get(name, p0[name])
    print(f"  {name:<18} {value:.10f}  truth {want:.10f}  nominal {p0[name]:.10f}  error {value - want:+.1e}")
