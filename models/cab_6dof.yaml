# Ref. 002's six-DOF commercial-vehicle cab on four air spring-damper units and lateral and
# longitudinal mount bushings, as a definition (docs/models.md, "cab_6dof"). The left and
# right units of an axle share one set of coefficients, as in the seed.
name: cab_6dof
description: "Six-DOF commercial-vehicle cab on four air spring-damper units (ref. 002 force laws) and lateral / longitudinal mount bushings; seven frame channels (4 vertical, 2 lateral, 1 longitudinal). Modes near ref. 002's roll 0.973, pitch 1.316, vertical 2.181 and lateral 7.827 Hz."
parameters:
  - {name: m, unit: "kg", default: 440, min: 1, max: 100000, description: "cab mass"}
  - {name: Ixx, unit: "kg m^2", default: 400, min: 0.01, max: 1000000, description: "roll moment of inertia about the centre of mass"}
  - {name: Iyy, unit: "kg m^2", default: 140, min: 0.01, max: 1000000, description: "pitch moment of inertia about the centre of mass"}
  - {name: Izz, unit: "kg m^2", default: 260, min: 0.01, max: 1000000, description: "yaw moment of inertia about the centre of mass"}
  - {name: lf, unit: "m", default: 1.45, min: 0, max: 5, description: "centre of mass to the front mounts, longitudinal"}
  - {name: lr, unit: "m", default: 0.35, min: 0, max: 5, description: "centre of mass to the rear mounts, longitudinal"}
  - {name: yf, unit: "m", default: 0.45, min: 0, max: 3, description: "half track of the front mounts"}
  - {name: yr, unit: "m", default: 0.5, min: 0, max: 3, description: "half track of the rear mounts"}
  - {name: h, unit: "m", default: 0.4, min: -3, max: 3, description: "height of the centre of mass above the mount points"}
  - {name: seat_x, unit: "m", default: 0.8, min: -5, max: 5, description: "seat-floor point ahead of the centre of mass"}
  - {name: seat_y, unit: "m", default: 0.5, min: -3, max: 3, description: "seat-floor point left of the centre of mass (driver)"}
  - {name: seat_z, unit: "m", default: -0.3, min: -3, max: 3, description: "seat-floor point above the centre of mass"}
  - {name: k_lat_front, unit: "N/m", default: 240000, min: 0, max: 1000000000, description: "lateral bushing stiffness per front mount"}
  - {name: k_lat_rear, unit: "N/m", default: 370000, min: 0, max: 1000000000, description: "lateral bushing stiffness per rear mount"}
  - {name: k_long_front, unit: "N/m", default: 210000, min: 0, max: 1000000000, description: "longitudinal bushing stiffness per front mount"}
  - {name: k_long_rear, unit: "N/m", default: 140000, min: 0, max: 1000000000, description: "longitudinal bushing stiffness per rear mount"}
  - {name: c_lat, unit: "N s/m", default: 1000, min: 0, max: 10000000, description: "lateral bushing damping per mount"}
  - {name: c_long, unit: "N s/m", default: 1000, min: 0, max: 10000000, description: "longitudinal bushing damping per mount"}
  - {name: front_k1, unit: "N/m", default: 2829, min: -100000000, max: 100000000, description: "front air spring: linear coefficient (stiffness at zero)"}
  - {name: front_k2, unit: "N/m^2", default: -1350000, min: -1000000000000, max: 1000000000000, description: "front air spring: quadratic coefficient"}
  - {name: front_k3, unit: "N/m^3", default: 126700000, min: -1000000000000000.0, max: 1000000000000000.0, description: "front air spring: cubic coefficient"}
  - {name: rear_k, unit: "N/m", default: 33370, min: -100000000, max: 100000000, description: "rear air spring: linear stiffness"}
  - {name: rear_a, unit: "m", default: -0.02, min: -1, max: 0, description: "rear air spring: lower end of the linear range (compression side)"}
  - {name: rear_b, unit: "m", default: 0.02, min: 0, max: 1, description: "rear air spring: upper end of the linear range (extension side)"}
  - {name: rear_d, unit: "N/m^2", default: -80750000, min: -1000000000000, max: 1000000000000, description: "rear air spring: quadratic coefficient above b"}
  - {name: rear_e, unit: "N/m^3", default: 15430000000, min: -1000000000000000.0, max: 1000000000000000.0, description: "rear air spring: cubic coefficient above b"}
  - {name: rear_f, unit: "N/m^2", default: 14370000, min: -1000000000000, max: 1000000000000, description: "rear air spring: quadratic coefficient below a"}
  - {name: rear_g, unit: "N/m^3", default: 2896000000, min: -1000000000000000.0, max: 1000000000000000.0, description: "rear air spring: cubic coefficient below a"}
  - {name: front_damper_c, unit: "N (s/m)^n", default: -45.911662126807826, min: -10000000, max: 0, description: "front damper: coefficient (the seed's sign: negative)"}
  - {name: front_damper_eta, unit: "1", default: -139, min: -10000, max: -1, description: "front damper: asymmetry coefficient (<= -1)"}
  - {name: front_damper_n, unit: "1", default: 0.7453, min: 0.1, max: 2, description: "front damper: velocity exponent"}
  - {name: front_damper_v_eps, unit: "m/s", default: 0.01, min: 1e-05, max: 1, description: "front damper: half-width of the linear region about v = 0"}
  - {name: rear_damper_c, unit: "N (s/m)^n", default: -756.6262657090899, min: -10000000, max: 0, description: "rear damper: coefficient (the seed's sign: negative)"}
  - {name: rear_damper_eta, unit: "1", default: -4.269, min: -10000, max: -1, description: "rear damper: asymmetry coefficient (<= -1)"}
  - {name: rear_damper_n, unit: "1", default: 0.4626, min: 0.1, max: 2, description: "rear damper: velocity exponent"}
  - {name: rear_damper_v_eps, unit: "m/s", default: 0.01, min: 1e-05, max: 1, description: "rear damper: half-width of the linear region about v = 0"}
bodies:
  - name: cab
    mass: m
    dofs: [x, y, z, roll, pitch, yaw]
    ixx: Ixx
    iyy: Iyy
    izz: Izz
    points:   # the mounts at the bushings, h below the centre of mass
      - {name: mount_fl, x: lf, y: yf, z: -h}
      - {name: mount_fr, x: lf, y: -yf, z: -h}
      - {name: mount_rl, x: -lr, y: yr, z: -h}
      - {name: mount_rr, x: -lr, y: -yr, z: -h}
      - {name: seat, x: seat_x, y: seat_y, z: seat_z}
inputs:   # a road reaches the rear mounts one mount spacing after the front ones; the frame
          # is rigid across its width (one lateral channel per axle, one longitudinal)
  - {name: fl}
  - {name: fr}
  - {name: rl, offset: lf + lr}
  - {name: rr, offset: lf + lr}
  - {name: lat_front, kind: frame}
  - {name: lat_rear, kind: frame, offset: lf + lr}
  - {name: long, kind: frame}
connections:
  - name: fl
    description: "vertical air spring-damper unit between cab and frame at fl"
    from: mount_fl
    to: fl
    elements:
      - {name: fl_spring, type: polynomial_spring, parameters: {k1: front_k1, k2: front_k2, k3: front_k3}}
      - {name: fl_damper, type: power_law_damper, parameters: {c: front_damper_c, eta: front_damper_eta, n: front_damper_n, v_eps: front_damper_v_eps}}
  - name: fr
    description: "vertical air spring-damper unit between cab and frame at fr"
    from: mount_fr
    to: fr
    elements:
      - {name: fr_spring, type: polynomial_spring, parameters: {k1: front_k1, k2: front_k2, k3: front_k3}}
      - {name: fr_damper, type: power_law_damper, parameters: {c: front_damper_c, eta: front_damper_eta, n: front_damper_n, v_eps: front_damper_v_eps}}
  - name: rl
    description: "vertical air spring-damper unit between cab and frame at rl"
    from: mount_rl
    to: rl
    elements:
      - {name: rl_spring, type: piecewise_spring, parameters: {k: rear_k, a: rear_a, b: rear_b, d: rear_d, e: rear_e, f: rear_f, g: rear_g}}
      - {name: rl_damper, type: power_law_damper, parameters: {c: rear_damper_c, eta: rear_damper_eta, n: rear_damper_n, v_eps: rear_damper_v_eps}}
  - name: rr
    description: "vertical air spring-damper unit between cab and frame at rr"
    from: mount_rr
    to: rr
    elements:
      - {name: rr_spring, type: piecewise_spring, parameters: {k: rear_k, a: rear_a, b: rear_b, d: rear_d, e: rear_e, f: rear_f, g: rear_g}}
      - {name: rr_damper, type: power_law_damper, parameters: {c: rear_damper_c, eta: rear_damper_eta, n: rear_damper_n, v_eps: rear_damper_v_eps}}
  - name: fl_lat
    description: "lat bushing between cab and frame at fl"
    from: mount_fl
    to: lat_front
    direction: y
    elements:
      - {name: fl_lat_spring, type: linear_spring, parameters: {k: k_lat_front}}
      - {name: fl_lat_damper, type: linear_damper, parameters: {c: c_lat}}
  - name: fr_lat
    description: "lat bushing between cab and frame at fr"
    from: mount_fr
    to: lat_front
    direction: y
    elements:
      - {name: fr_lat_spring, type: linear_spring, parameters: {k: k_lat_front}}
      - {name: fr_lat_damper, type: linear_damper, parameters: {c: c_lat}}
  - name: rl_lat
    description: "lat bushing between cab and frame at rl"
    from: mount_rl
    to: lat_rear
    direction: y
    elements:
      - {name: rl_lat_spring, type: linear_spring, parameters: {k: k_lat_rear}}
      - {name: rl_lat_damper, type: linear_damper, parameters: {c: c_lat}}
  - name: rr_lat
    description: "lat bushing between cab and frame at rr"
    from: mount_rr
    to: lat_rear
    direction: y
    elements:
      - {name: rr_lat_spring, type: linear_spring, parameters: {k: k_lat_rear}}
      - {name: rr_lat_damper, type: linear_damper, parameters: {c: c_lat}}
  - name: fl_long
    description: "long bushing between cab and frame at fl"
    from: mount_fl
    to: long
    direction: x
    elements:
      - {name: fl_long_spring, type: linear_spring, parameters: {k: k_long_front}}
      - {name: fl_long_damper, type: linear_damper, parameters: {c: c_long}}
  - name: fr_long
    description: "long bushing between cab and frame at fr"
    from: mount_fr
    to: long
    direction: x
    elements:
      - {name: fr_long_spring, type: linear_spring, parameters: {k: k_long_front}}
      - {name: fr_long_damper, type: linear_damper, parameters: {c: c_long}}
  - name: rl_long
    description: "long bushing between cab and frame at rl"
    from: mount_rl
    to: long
    direction: x
    elements:
      - {name: rl_long_spring, type: linear_spring, parameters: {k: k_long_rear}}
      - {name: rl_long_damper, type: linear_damper, parameters: {c: c_long}}
  - name: rr_long
    description: "long bushing between cab and frame at rr"
    from: mount_rr
    to: long
    direction: x
    elements:
      - {name: rr_long_spring, type: linear_spring, parameters: {k: k_long_rear}}
      - {name: rr_long_damper, type: linear_damper, parameters: {c: c_long}}
outputs:
  - {name: seat_x_acc, point: seat, direction: x, quantity: acceleration, description: "longitudinal acceleration at the seat-floor point"}
  - {name: seat_y_acc, point: seat, direction: y, quantity: acceleration, description: "lateral acceleration at the seat-floor point"}
  - {name: seat_z_acc, point: seat, direction: z, quantity: acceleration, description: "vertical acceleration at the seat-floor point"}
  - {name: x_disp, point: cab, direction: x, quantity: displacement, description: "centre-of-mass longitudinal displacement, forward positive"}
  - {name: y_disp, point: cab, direction: y, quantity: displacement, description: "centre-of-mass lateral displacement, left positive"}
  - {name: z_disp, point: cab, direction: z, quantity: displacement, description: "centre-of-mass vertical displacement, up positive"}
  - {name: roll_angle, body: cab, direction: roll, quantity: displacement, description: "roll angle, left side up positive"}
  - {name: pitch_angle, body: cab, direction: pitch, quantity: displacement, description: "pitch angle, front down positive"}
  - {name: yaw_angle, body: cab, direction: yaw, quantity: displacement, description: "yaw angle, nose left positive"}
  - {name: x_acc, point: cab, direction: x, quantity: acceleration, description: "centre-of-mass longitudinal acceleration"}
  - {name: y_acc, point: cab, direction: y, quantity: acceleration, description: "centre-of-mass lateral acceleration"}
  - {name: z_acc, point: cab, direction: z, quantity: acceleration, description: "centre-of-mass vertical acceleration"}
  - {name: roll_acc, body: cab, direction: roll, quantity: acceleration, description: "roll acceleration"}
  - {name: pitch_acc, body: cab, direction: pitch, quantity: acceleration, description: "pitch acceleration"}
  - {name: yaw_acc, body: cab, direction: yaw, quantity: acceleration, description: "yaw acceleration"}
  - {name: fl_acc, point: mount_fl, direction: z, quantity: acceleration, description: "fl cab vertical acceleration above the mount (upper end)"}
  - {name: fr_acc, point: mount_fr, direction: z, quantity: acceleration, description: "fr cab vertical acceleration above the mount (upper end)"}
  - {name: rl_acc, point: mount_rl, direction: z, quantity: acceleration, description: "rl cab vertical acceleration above the mount (upper end)"}
  - {name: rr_acc, point: mount_rr, direction: z, quantity: acceleration, description: "rr cab vertical acceleration above the mount (upper end)"}
  - {name: fl_travel, connection: fl, quantity: deflection, description: "fl air unit travel cab - frame, extension positive"}
  - {name: fr_travel, connection: fr, quantity: deflection, description: "fr air unit travel cab - frame, extension positive"}
  - {name: rl_travel, connection: rl, quantity: deflection, description: "rl air unit travel cab - frame, extension positive"}
  - {name: rr_travel, connection: rr, quantity: deflection, description: "rr air unit travel cab - frame, extension positive"}
  - {name: fl_force, connection: fl, quantity: force, description: "fl dynamic air unit force, tension positive"}
  - {name: fr_force, connection: fr, quantity: force, description: "fr dynamic air unit force, tension positive"}
  - {name: rl_force, connection: rl, quantity: force, description: "rl dynamic air unit force, tension positive"}
  - {name: rr_force, connection: rr, quantity: force, description: "rr dynamic air unit force, tension positive"}
  - {name: fl_lat_force, connection: fl_lat, quantity: force, description: "fl lateral bushing force, tension (cab pulled right) positive"}
  - {name: fr_lat_force, connection: fr_lat, quantity: force, description: "fr lateral bushing force, tension (cab pulled right) positive"}
  - {name: rl_lat_force, connection: rl_lat, quantity: force, description: "rl lateral bushing force, tension (cab pulled right) positive"}
  - {name: rr_lat_force, connection: rr_lat, quantity: force, description: "rr lateral bushing force, tension (cab pulled right) positive"}
  - {name: fl_long_force, connection: fl_long, quantity: force, description: "fl longitudinal bushing force, tension positive"}
  - {name: fr_long_force, connection: fr_long, quantity: force, description: "fr longitudinal bushing force, tension positive"}
  - {name: rl_long_force, connection: rl_long, quantity: force, description: "rl longitudinal bushing force, tension positive"}
  - {name: rr_long_force, connection: rr_long, quantity: force, description: "rr longitudinal bushing force, tension positive"}
