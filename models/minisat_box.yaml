# The box-shaped minisatellite of van der Ha & Lappas (2007), Table 2: four side faces of
# 0.8 m x 1.1 m (a 1.1 m x 1.1 m x 0.8 m box, its 0.8 m edges along the spin axis +Z), every
# surface a near-perfect specular reflector (rho ~ 1: here specular 1, diffuse 0), and a
# centre-of-pressure offset r_z = 0.03 m along the spin axis: the box's centre lies 3 cm above the
# centre of mass. Spin about +Z at 10 rpm with I_z = 70 kg m^2 (`pixsrp drift --inertia 70
# --spin-rpm 10`); the paper's largest yearly excursion with the axis at the ecliptic pole is
# 1.60 deg (Eq. 60). The mass is that of a uniform box with that I_z.
name: Box minisatellite (van der Ha & Lappas 2007, Table 2)
units: m
mass: 347.1
center_of_mass: [0.0, 0.0, 0.0]
materials:
  mirror: {specular: 1.0, diffuse: 0.0}
components:
  - name: body
    box: {center: [0, 0, 0.03], size: [1.1, 1.1, 0.8]}
    material: mirror
