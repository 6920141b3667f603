# A CONTOUR-like spinning deep-space probe: the cylinder of van der Ha & Lappas (2007), Table 2.
# Height h = 1.75 m, radius r_cyl = 0.9 m (side area 2 pi h r_cyl = 9.90 m^2), every surface a
# near-perfect specular reflector (rho ~ 1: here specular 1, diffuse 0), and the worst-case
# centre-of-pressure offset r_z = 0.05 m along the spin axis (+Z): the cylinder's centre lies
# 5 cm above the centre of mass. Spin about +Z at 15 rpm with I_z = 285 kg m^2 (`pixsrp drift
# --inertia 285 --spin-rpm 15`); the paper's largest yearly excursion with the axis at the
# ecliptic pole is 1.23 deg (Eq. 60). The mass is that of a uniform cylinder with that I_z.
name: CONTOUR-like cylinder (van der Ha & Lappas 2007, Table 2)
units: m
mass: 703.7
center_of_mass: [0.0, 0.0, 0.0]
materials:
  mirror: {specular: 1.0, diffuse: 0.0}
components:
  - name: body
    cylinder: {base: [0, 0, -0.825], top: [0, 0, 0.925], radius: 0.9, facing: outward, caps: true}
    material: mirror
