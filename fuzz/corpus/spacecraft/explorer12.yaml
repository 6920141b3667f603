# An Explorer XII-like spinner with four tilted solar paddles, from the parameters of Fedor
# (1963), "The effect of solar radiation pressure on the spin of Explorer XII", NASA TN D-1855:
#   paddle area A0 = 1.75 ft^2 = 0.16258 m^2 (squares of side 0.40321 m),
#   distance from the spin axis to a paddle's centroid h = 2.35 ft = 0.71628 m,
#   angle between a paddle's normal and the spin axis nz = 59 deg 47 min,
#   specular reflectivity rho = 0.10 (both sides alike: Fedor's |cos| areas),
#   spin-axis moment of inertia I = 3.53 slug ft^2 = 4.786 kg m^2 (`pixsrp spinrate --inertia 4.786`).
# Paddle k lies along the radial direction at azimuth 90k deg about the spin axis +Z, turned about
# its radial arm so that its front normal is sin(nz) t + cos(nz) z, t the tangent pointing the way
# of a right-handed spin about +Z (a windmill): with the Sun below the spin equator (phi > 90 deg)
# the torque about +Z is positive and the satellite spins up (Fedor's sign rule). The body is an
# octagon-sized cylinder (radius 0.33 m, height 0.5 m) whose shadow on the paddles stands in for
# Fedor's shadow factor K; it adds no torque about the axis of its own. Mass: Explorer XII's 37.6 kg.
name: Explorer XII-like spinner (Fedor 1963)
units: m
mass: 37.6
center_of_mass: [0.0, 0.0, 0.0]
materials:
  cells: {specular: 0.10, diffuse: 0.0}
  skin:  {specular: 0.10, diffuse: 0.20}
components:
  - name: body
    cylinder: {base: [0, 0, -0.25], top: [0, 0, 0.25], radius: 0.33, facing: outward, caps: true}
    material: skin
  - name: paddle_px
    polygon: [[0.514674, -0.101463, 0.174214], [0.917886, -0.101463, 0.174214], [0.917886, 0.101463, -0.174214], [0.514674, 0.101463, -0.174214]]
    material: cells
  - name: paddle_py
    polygon: [[0.101463, 0.514674, 0.174214], [0.101463, 0.917886, 0.174214], [-0.101463, 0.917886, -0.174214], [-0.101463, 0.514674, -0.174214]]
    material: cells
  - name: paddle_mx
    polygon: [[-0.514674, 0.101463, 0.174214], [-0.917886, 0.101463, 0.174214], [-0.917886, -0.101463, -0.174214], [-0.514674, -0.101463, -0.174214]]
    material: cells
  - name: paddle_my
    polygon: [[-0.101463, -0.514674, 0.174214], [-0.101463, -0.917886, 0.174214], [0.101463, -0.917886, -0.174214], [0.101463, -0.514674, -0.174214]]
    material: cells
