# The two-DOF bounce-pitch half car (ref. 004) as a definition: the compiled half_car, written
# in the format of docs/models.md. Pitch here is ISO 8855's (positive lowers the nose); the
# half car reports it nose up positive, hence the scale of -1 on the pitch outputs.
name: half_car
description: >-
  Two-DOF bounce-pitch half car, suspensions acting directly on the road (ref. 004);
  rear input delayed by the wheelbase l1 + l2 over the speed.
parameters:
  - {name: m, unit: kg, description: body mass, default: 1580, min: 1, max: 1.0e6}
  - {name: J, unit: kg m^2, description: pitch moment of inertia about the centre of gravity, default: 2500, min: 0.01, max: 1.0e7}
  - {name: k1, unit: N/m, description: front suspension stiffness (both wheels), default: 29350, min: 0, max: 1.0e7}
  - {name: k2, unit: N/m, description: rear suspension stiffness (both wheels), default: 24730, min: 0, max: 1.0e7}
  - {name: c1, unit: N s/m, description: front suspension damping, default: 3890, min: 0, max: 1.0e6}
  - {name: c2, unit: N s/m, description: rear suspension damping, default: 2915, min: 0, max: 1.0e6}
  - {name: l1, unit: m, description: centre of gravity to front axle, default: 1.00, min: 0, max: 10}
  - {name: l2, unit: m, description: centre of gravity to rear axle, default: 1.43, min: 0, max: 10}
bodies:
  - name: body
    mass: m
    dofs: [z, pitch]
    iyy: J
    points:
      - {name: body_front, x: l1}
      - {name: body_rear, x: -l2}
inputs:
  - {name: front}
  - {name: rear, offset: l1 + l2}
connections:
  - name: front
    description: between the body at the front axle and the front road input
    from: body_front
    to: front
    elements:
      - {name: front_spring, type: linear_spring, parameters: {k: k1}}
      - {name: front_damper, type: linear_damper, parameters: {c: c1}}
  - name: rear
    description: between the body at the rear axle and the rear road input
    from: body_rear
    to: rear
    elements:
      - {name: rear_spring, type: linear_spring, parameters: {k: k2}}
      - {name: rear_damper, type: linear_damper, parameters: {c: c2}}
outputs:
  - {name: bounce_disp, point: body, direction: z, quantity: displacement, description: "centre-of-gravity displacement, up positive"}
  - {name: bounce_vel, point: body, direction: z, quantity: velocity, description: centre-of-gravity velocity}
  - {name: bounce_acc, point: body, direction: z, quantity: acceleration, description: centre-of-gravity acceleration}
  - {name: pitch_angle, body: body, direction: pitch, quantity: displacement, scale: -1, description: "pitch angle, nose up positive"}
  - {name: pitch_rate, body: body, direction: pitch, quantity: velocity, scale: -1, description: pitch rate}
  - {name: pitch_acc, body: body, direction: pitch, quantity: acceleration, scale: -1, description: pitch acceleration}
  - {name: front_disp, point: body_front, direction: z, quantity: displacement, description: body displacement above the front axle}
  - {name: rear_disp, point: body_rear, direction: z, quantity: displacement, description: body displacement above the rear axle}
  - {name: front_acc, point: body_front, direction: z, quantity: acceleration, description: body acceleration above the front axle}
  - {name: rear_acc, point: body_rear, direction: z, quantity: acceleration, description: body acceleration above the rear axle}
  - {name: front_travel, connection: front, quantity: deflection, description: "front suspension travel body - road, extension positive"}
  - {name: rear_travel, connection: rear, quantity: deflection, description: "rear suspension travel body - road, extension positive"}
  - {name: front_force, connection: front, quantity: force, description: "dynamic front suspension force, tension positive"}
  - {name: rear_force, connection: rear, quantity: force, description: "dynamic rear suspension force, tension positive"}
  - {name: front_road, input: front, quantity: displacement, description: road displacement under the front axle}
  - {name: rear_road, input: rear, quantity: displacement, description: road displacement under the rear axle}
