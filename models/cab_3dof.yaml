# Ref. 001's three-DOF truck cab (bounce, pitch, roll) on four spring-damper mounts
# driven by the frame at each mount, as a definition (docs/models.md, "cab_3dof").
# Ref. 001's signs are ISO 8855's: pitch front down positive, roll left side up.
name: cab_3dof
description: "Three-DOF truck cab (bounce, pitch, roll) on four spring-damper mounts driven by the frame's vertical motion at each mount (ref. 001). Rear mounts see a road input lc1 + lc2 later."
parameters:
  - {name: m, unit: "kg", default: 865, min: 1, max: 100000, description: "cab system mass (cab, seat, driver)"}
  - {name: Icx, unit: "kg m^2", default: 816, min: 0.01, max: 1000000, description: "roll moment of inertia about the centre of mass"}
  - {name: Icy, unit: "kg m^2", default: 778, min: 0.01, max: 1000000, description: "pitch moment of inertia about the centre of mass"}
  - {name: lc1, unit: "m", default: 0.7, min: 0, max: 5, description: "centre of mass to the front mounts, longitudinal"}
  - {name: lc2, unit: "m", default: 0.9, min: 0, max: 5, description: "centre of mass to the rear mounts, longitudinal"}
  - {name: lcfl, unit: "m", default: 0.55, min: 0, max: 3, description: "centre of mass to the front-left mount, lateral"}
  - {name: lcfr, unit: "m", default: 0.55, min: 0, max: 3, description: "centre of mass to the front-right mount, lateral"}
  - {name: lcrl, unit: "m", default: 0.5, min: 0, max: 3, description: "centre of mass to the rear-left mount, lateral"}
  - {name: lcrr, unit: "m", default: 0.5, min: 0, max: 3, description: "centre of mass to the rear-right mount, lateral"}
  - {name: rx, unit: "m", default: 0.4, min: -5, max: 5, description: "seat point ahead of the centre of mass"}
  - {name: ry, unit: "m", default: 0.45, min: -3, max: 3, description: "seat point left of the centre of mass (driver on the left)"}
  - {name: k_fl, unit: "N/m", default: 23500, min: 0, max: 10000000, description: "front-left mount stiffness"}
  - {name: k_fr, unit: "N/m", default: 23500, min: 0, max: 10000000, description: "front-right mount stiffness"}
  - {name: k_rl, unit: "N/m", default: 23500, min: 0, max: 10000000, description: "rear-left mount stiffness"}
  - {name: k_rr, unit: "N/m", default: 23500, min: 0, max: 10000000, description: "rear-right mount stiffness"}
  - {name: c_fl, unit: "N s/m", default: 1402, min: 0, max: 1000000, description: "front-left mount damping"}
  - {name: c_fr, unit: "N s/m", default: 1399, min: 0, max: 1000000, description: "front-right mount damping"}
  - {name: c_rl, unit: "N s/m", default: 1392, min: 0, max: 1000000, description: "rear-left mount damping"}
  - {name: c_rr, unit: "N s/m", default: 1407, min: 0, max: 1000000, description: "rear-right mount damping"}
bodies:
  - name: cab
    mass: m
    dofs: [z, pitch, roll]
    ixx: Icx
    iyy: Icy
    points:
      - {name: mount_fl, x: lc1, y: lcfl}
      - {name: mount_fr, x: lc1, y: -lcfr}
      - {name: mount_rl, x: -lc2, y: lcrl}
      - {name: mount_rr, x: -lc2, y: -lcrr}
      - {name: seat, x: rx, y: ry}
inputs:   # the frame under each mount; a road reaches the rear mounts lc1 + lc2 later
  - {name: fl}
  - {name: fr}
  - {name: rl, offset: lc1 + lc2}
  - {name: rr, offset: lc1 + lc2}
connections:
  - name: fl
    description: "between the cab and the frame at the fl mount"
    from: mount_fl
    to: fl
    elements:
      - {name: fl_spring, type: linear_spring, parameters: {k: k_fl}}
      - {name: fl_damper, type: linear_damper, parameters: {c: c_fl}}
  - name: fr
    description: "between the cab and the frame at the fr mount"
    from: mount_fr
    to: fr
    elements:
      - {name: fr_spring, type: linear_spring, parameters: {k: k_fr}}
      - {name: fr_damper, type: linear_damper, parameters: {c: c_fr}}
  - name: rl
    description: "between the cab and the frame at the rl mount"
    from: mount_rl
    to: rl
    elements:
      - {name: rl_spring, type: linear_spring, parameters: {k: k_rl}}
      - {name: rl_damper, type: linear_damper, parameters: {c: c_rl}}
  - name: rr
    description: "between the cab and the frame at the rr mount"
    from: mount_rr
    to: rr
    elements:
      - {name: rr_spring, type: linear_spring, parameters: {k: k_rr}}
      - {name: rr_damper, type: linear_damper, parameters: {c: c_rr}}
outputs:
  - {name: seat_disp, point: seat, direction: z, quantity: displacement, description: "vertical displacement at the seat point (rx, ry)"}
  - {name: seat_acc, point: seat, direction: z, quantity: acceleration, description: "vertical acceleration at the seat point (rx, ry)"}
  - {name: bounce_disp, point: cab, direction: z, quantity: displacement, description: "centre-of-mass displacement, up positive"}
  - {name: bounce_vel, point: cab, direction: z, quantity: velocity, description: "centre-of-mass velocity"}
  - {name: bounce_acc, point: cab, direction: z, quantity: acceleration, description: "centre-of-mass acceleration"}
  - {name: pitch_angle, body: cab, direction: pitch, quantity: displacement, description: "pitch angle, front down positive (ref. 001)"}
  - {name: pitch_rate, body: cab, direction: pitch, quantity: velocity, description: "pitch rate"}
  - {name: pitch_acc, body: cab, direction: pitch, quantity: acceleration, description: "pitch acceleration"}
  - {name: roll_angle, body: cab, direction: roll, quantity: displacement, description: "roll angle, left side up positive (ref. 001)"}
  - {name: roll_rate, body: cab, direction: roll, quantity: velocity, description: "roll rate"}
  - {name: roll_acc, body: cab, direction: roll, quantity: acceleration, description: "roll acceleration"}
  - {name: fl_acc, point: mount_fl, direction: z, quantity: acceleration, description: "cab vertical acceleration above the fl mount"}
  - {name: fr_acc, point: mount_fr, direction: z, quantity: acceleration, description: "cab vertical acceleration above the fr mount"}
  - {name: rl_acc, point: mount_rl, direction: z, quantity: acceleration, description: "cab vertical acceleration above the rl mount"}
  - {name: rr_acc, point: mount_rr, direction: z, quantity: acceleration, description: "cab vertical acceleration above the rr mount"}
  - {name: fl_travel, connection: fl, quantity: deflection, description: "fl mount travel cab - frame, extension positive"}
  - {name: fr_travel, connection: fr, quantity: deflection, description: "fr mount travel cab - frame, extension positive"}
  - {name: rl_travel, connection: rl, quantity: deflection, description: "rl mount travel cab - frame, extension positive"}
  - {name: rr_travel, connection: rr, quantity: deflection, description: "rr mount travel cab - frame, extension positive"}
  - {name: fl_force, connection: fl, quantity: force, description: "dynamic fl mount force, tension positive"}
  - {name: fr_force, connection: fr, quantity: force, description: "dynamic fr mount force, tension positive"}
  - {name: rl_force, connection: rl, quantity: force, description: "dynamic rl mount force, tension positive"}
  - {name: rr_force, connection: rr, quantity: force, description: "dynamic rr mount force, tension positive"}
  - {name: fl_frame, input: fl, quantity: displacement, description: "frame displacement under the fl mount"}
  - {name: fr_frame, input: fr, quantity: displacement, description: "frame displacement under the fr mount"}
  - {name: rl_frame, input: rl, quantity: displacement, description: "frame displacement under the rl mount"}
  - {name: rr_frame, input: rr, quantity: displacement, description: "frame displacement under the rr mount"}
