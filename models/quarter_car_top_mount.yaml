# Ref. 000's quarter vehicle with the nonlinear damper top mount, as a definition
# (docs/models.md, "quarter_car_top_mount"). The strut's damper power-law roles (cp, eta, n)
# stay unbound: they are addressed as strut.cp, strut.eta, strut.n.
name: quarter_car_top_mount
description: "Ref. 000 quarter vehicle: body on a main spring and a damper in series with a rubber top mount (cubic elastic + Berg friction + Maxwell), wheel on the tyre, road input."
parameters:
  - {name: mb, unit: "kg", default: 270.8, min: 1, max: 100000, description: "body (sprung) mass of the corner"}
  - {name: mw, unit: "kg", default: 46.5, min: 0.1, max: 10000, description: "wheel (unsprung) mass"}
  - {name: ks, unit: "N/m", default: 32000, min: 0, max: 10000000, description: "main spring stiffness"}
  - {name: kt, unit: "N/m", default: 320000, min: 0, max: 100000000, description: "tyre vertical stiffness"}
  - {name: ct, unit: "N s/m", default: 200, min: 0, max: 1000000, description: "tyre vertical damping"}
  - {name: c, unit: "N s/m", default: 1500, min: 1, max: 1000000, description: "damper linear damping"}
  - {name: ke1, unit: "N/m", default: 500000, min: 0, max: 10000000000, description: "top mount linear stiffness"}
  - {name: ke2, unit: "N/m^2", default: 0, min: -10000000000000, max: 10000000000000, description: "top mount quadratic stiffness"}
  - {name: ke3, unit: "N/m^3", default: 20000000000, min: -1e+16, max: 1e+16, description: "top mount cubic stiffness"}
  - {name: ffr_max, unit: "N", default: 30, min: 0, max: 100000, description: "top mount maximum friction force"}
  - {name: x_fr, unit: "m", default: 0.0002, min: 1e-07, max: 0.1, description: "top mount friction development displacement"}
  - {name: kd, unit: "N/m", default: 200000, min: 0, max: 10000000000, description: "top mount Maxwell spring stiffness"}
  - {name: cd, unit: "N s/m", default: 200, min: 0.001, max: 10000000, description: "top mount Maxwell damping"}
  - {name: fd, unit: "-", default: 1, min: 0.01, max: 100, description: "scale of the top mount's viscous damping (ref. 000's Fd)"}
bodies:
  - {name: body, mass: mb}
  - {name: wheel, mass: mw}
inputs:
  - {name: road}
connections:
  - name: suspension
    description: "between body and wheel, parallel to the strut (deflection body - wheel)"
    from: body
    to: wheel
    elements:
      - {name: spring, type: linear_spring, parameters: {k: ks}}
  - name: strut
    description: "damper in series with the top mount, between body and wheel (deflection body - wheel)"
    from: body
    to: wheel
    elements:
      - {name: strut, type: series_damper_mount, parameters: {c: c, ke1: ke1, ke2: ke2, ke3: ke3, ffr_max: ffr_max, x_fr: x_fr, kd: kd, cd: cd, fd: fd}}
  - name: tyre
    description: "between wheel and road (deflection wheel - road)"
    from: wheel
    to: road
    elements:
      - {name: tyre_spring, type: linear_spring, parameters: {k: kt}}
      - {name: tyre_damper, type: linear_damper, parameters: {c: ct}}
outputs:
  - {name: body_disp, point: body, direction: z, quantity: displacement, description: "body displacement from static equilibrium, up positive"}
  - {name: body_vel, point: body, direction: z, quantity: velocity, description: "body velocity"}
  - {name: body_acc, point: body, direction: z, quantity: acceleration, description: "body acceleration"}
  - {name: wheel_disp, point: wheel, direction: z, quantity: displacement, description: "wheel displacement from static equilibrium"}
  - {name: wheel_vel, point: wheel, direction: z, quantity: velocity, description: "wheel velocity"}
  - {name: wheel_acc, point: wheel, direction: z, quantity: acceleration, description: "wheel acceleration"}
  - {name: susp_travel, connection: suspension, quantity: deflection, description: "suspension travel body - wheel, extension positive"}
  - {name: tmd, element: strut, quantity: mount_deflection, description: "top mount deformation Xb - Xk, extension positive"}
  - {name: damper_travel, terms: [{connection: suspension, quantity: deflection}, {element: strut, quantity: mount_deflection, scale: -1}], description: "damper travel Xk - Xw, extension positive"}
  - {name: damper_force, element: strut, quantity: force, description: "damper force, tension positive"}
  - {name: mount_force, element: strut, quantity: force, description: "top mount force on the body, tension positive (= damper_force)"}
  - {name: susp_force, terms: [{connection: suspension, quantity: force}, {connection: strut, quantity: force}], description: "total force between body and wheel, tension positive"}
  - {name: tyre_deflection, connection: tyre, quantity: deflection, scale: -1, description: "dynamic tyre deflection road - wheel, compression positive"}
  - {name: tyre_force, connection: tyre, quantity: force, scale: -1, description: "dynamic tyre contact force, compression positive"}
  - {name: road_disp, input: road, quantity: displacement, description: "road displacement under the wheel"}
  - {name: road_vel, input: road, quantity: velocity, description: "road vertical velocity under the wheel"}
