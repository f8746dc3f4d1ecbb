# A 7-DOF full vehicle: the body in heave, pitch and roll on four suspensions, four wheels on
# their tyres, four road inputs on two ISO 8608 wheel tracks with the rear axle delayed by the
# wheelbase. A mid-size saloon; the figures are typical of the class, not of one car.
# docs/models.md ("Writing a model") explains each part; a study names this file as
#   model: {definition: models/full_car_7dof.yaml}
name: full_car_7dof
description: >-
  Seven-DOF full vehicle: body heave/pitch/roll, four wheels, four road inputs on two
  coherent ISO 8608 tracks, rear inputs delayed by the wheelbase a + b over the speed.
parameters:
  - {name: m, unit: kg, description: sprung (body) mass, default: 1400, min: 100, max: 1.0e5}
  - {name: Ixx, unit: kg m^2, description: roll moment of inertia of the body, default: 460, min: 1, max: 1.0e6}
  - {name: Iyy, unit: kg m^2, description: pitch moment of inertia of the body, default: 2100, min: 1, max: 1.0e6}
  - {name: a, unit: m, description: centre of gravity to front axle, default: 1.2, min: 0.1, max: 5}
  - {name: b, unit: m, description: centre of gravity to rear axle, default: 1.5, min: 0.1, max: 5}
  - {name: tf, unit: m, description: front track, default: 1.55, min: 0.5, max: 3}
  - {name: tr, unit: m, description: rear track, default: 1.55, min: 0.5, max: 3}
  - {name: mu_f, unit: kg, description: front unsprung mass per corner, default: 40, min: 1, max: 1000}
  - {name: mu_r, unit: kg, description: rear unsprung mass per corner, default: 36, min: 1, max: 1000}
  - {name: ks_f, unit: N/m, description: front suspension stiffness per corner, default: 25000, min: 0, max: 1.0e7}
  - {name: ks_r, unit: N/m, description: rear suspension stiffness per corner, default: 22000, min: 0, max: 1.0e7}
  - {name: cs_f, unit: N s/m, description: front damping per corner, default: 1800, min: 0, max: 1.0e6}
  - {name: cs_r, unit: N s/m, description: rear damping per corner, default: 1600, min: 0, max: 1.0e6}
  - {name: kt, unit: N/m, description: tyre vertical stiffness, default: 200000, min: 0, max: 1.0e8}
bodies:
  - name: body
    mass: m
    dofs: [z, pitch, roll]
    ixx: Ixx
    iyy: Iyy
    points:                       # x forward, y left, z up, from the centre of gravity
      - {name: body_fl, x: a, y: tf / 2}
      - {name: body_fr, x: a, y: -tf / 2}
      - {name: body_rl, x: -b, y: tr / 2}
      - {name: body_rr, x: -b, y: -tr / 2}
  - {name: wheel_fl, mass: mu_f}
  - {name: wheel_fr, mass: mu_f}
  - {name: wheel_rl, mass: mu_r}
  - {name: wheel_rr, mass: mu_r}
inputs:                           # offset: m behind the front axle
  - {name: road_fl, track: left}
  - {name: road_fr, track: right}
  - {name: road_rl, track: left, offset: a + b}
  - {name: road_rr, track: right, offset: a + b}
connections:
  - {name: susp_fl, from: body_fl, to: wheel_fl, elements: [{name: spring_fl, type: linear_spring, parameters: {k: ks_f}}, {name: damper_fl, type: linear_damper, parameters: {c: cs_f}}]}
  - {name: susp_fr, from: body_fr, to: wheel_fr, elements: [{name: spring_fr, type: linear_spring, parameters: {k: ks_f}}, {name: damper_fr, type: linear_damper, parameters: {c: cs_f}}]}
  - {name: susp_rl, from: body_rl, to: wheel_rl, elements: [{name: spring_rl, type: linear_spring, parameters: {k: ks_r}}, {name: damper_rl, type: linear_damper, parameters: {c: cs_r}}]}
  - {name: susp_rr, from: body_rr, to: wheel_rr, elements: [{name: spring_rr, type: linear_spring, parameters: {k: ks_r}}, {name: damper_rr, type: linear_damper, parameters: {c: cs_r}}]}
  - {name: tyre_fl, from: wheel_fl, to: road_fl, elements: [{name: tyre_spring_fl, type: linear_spring, parameters: {k: kt}}]}
  - {name: tyre_fr, from: wheel_fr, to: road_fr, elements: [{name: tyre_spring_fr, type: linear_spring, parameters: {k: kt}}]}
  - {name: tyre_rl, from: wheel_rl, to: road_rl, elements: [{name: tyre_spring_rl, type: linear_spring, parameters: {k: kt}}]}
  - {name: tyre_rr, from: wheel_rr, to: road_rr, elements: [{name: tyre_spring_rr, type: linear_spring, parameters: {k: kt}}]}
outputs:
  - {name: body_acc, point: body, direction: z, quantity: acceleration}
  - {name: pitch_acc, body: body, direction: pitch, quantity: acceleration}
  - {name: roll_acc, body: body, direction: roll, quantity: acceleration}
  - {name: body_fl_acc, point: body_fl, direction: z, quantity: acceleration}
  - {name: body_rr_acc, point: body_rr, direction: z, quantity: acceleration}
  - {name: travel_fl, connection: susp_fl, quantity: deflection}
  - {name: travel_fr, connection: susp_fr, quantity: deflection}
  - {name: travel_rl, connection: susp_rl, quantity: deflection}
  - {name: travel_rr, connection: susp_rr, quantity: deflection}
  # Compression and contact force positive, as tyre people read them.
  - {name: tyre_force_fl, connection: tyre_fl, quantity: force, scale: -1}
  - {name: tyre_force_rl, connection: tyre_rl, quantity: force, scale: -1}
  - {name: road_fl, input: road_fl, quantity: displacement}
  - {name: road_fr, input: road_fr, quantity: displacement}
