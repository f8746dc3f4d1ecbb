# The two-DOF quarter car as a definition: the compiled quarter_car, written in the format of
# docs/models.md ("Writing a model"). tests/defined_models_test.cc holds the two equal.
name: quarter_car
description: >-
  Two-DOF quarter car: body on the suspension, wheel on the tyre, road input.
  Defaults: ref. 004 sports car.
parameters:
  - {name: ms, unit: kg, description: sprung (body) mass of the corner, default: 395, min: 1, max: 1.0e5}
  - {name: mu, unit: kg, description: unsprung (wheel) mass, default: 38, min: 0.1, max: 1.0e4}
  - {name: ks, unit: N/m, description: suspension spring stiffness, default: 29300, min: 0, max: 1.0e7}
  - {name: cs, unit: N s/m, description: suspension damping, default: 3000, min: 0, max: 1.0e6}
  - {name: kt, unit: N/m, description: tyre vertical stiffness, default: 290000, min: 0, max: 1.0e8}
  - {name: ct, unit: N s/m, description: tyre vertical damping, default: 3100, min: 0, max: 1.0e6}
bodies:
  - {name: body, mass: ms}
  - {name: wheel, mass: mu}
inputs:
  - {name: road}
connections:
  - name: suspension
    description: between body and wheel (deflection body - wheel)
    from: body
    to: wheel
    elements:
      - {name: spring, type: linear_spring, parameters: {k: ks}}
      - {name: damper, type: linear_damper, parameters: {c: cs}}
  - name: tyre
    description: between wheel and road (deflection wheel - road)
    from: wheel
    to: road
    elements:
      - {name: tyre_spring, type: linear_spring, parameters: {k: kt}}
      - {name: tyre_damper, type: linear_damper, parameters: {c: ct}}
outputs:
  - {name: body_disp, point: body, direction: z, quantity: displacement, description: "body displacement from static equilibrium, up positive"}
  - {name: body_vel, point: body, direction: z, quantity: velocity, description: body velocity}
  - {name: body_acc, point: body, direction: z, quantity: acceleration, description: body acceleration}
  - {name: wheel_disp, point: wheel, direction: z, quantity: displacement, description: wheel displacement from static equilibrium}
  - {name: wheel_vel, point: wheel, direction: z, quantity: velocity, description: wheel velocity}
  - {name: wheel_acc, point: wheel, direction: z, quantity: acceleration, description: wheel acceleration}
  - {name: susp_travel, connection: suspension, quantity: deflection, description: "suspension travel body - wheel, extension positive"}
  - {name: susp_vel, connection: suspension, quantity: rate, description: suspension extension rate}
  - {name: susp_force, connection: suspension, quantity: force, description: "dynamic suspension force, tension positive"}
  # Tyre people read compression and contact force positive: the negated extension and tension.
  - {name: tyre_deflection, connection: tyre, quantity: deflection, scale: -1, description: "dynamic tyre deflection road - wheel, compression positive"}
  - {name: tyre_force, connection: tyre, quantity: force, scale: -1, description: "dynamic tyre contact force, compression positive"}
  - {name: road_disp, input: road, quantity: displacement, description: road displacement under the wheel}
  - {name: road_vel, input: road, quantity: velocity, description: road vertical velocity under the wheel}
