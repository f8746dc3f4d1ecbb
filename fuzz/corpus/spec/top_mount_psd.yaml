name: "top mount"
model: {topology: quarter_car_top_mount, parameters: {ms: 400}}
variables:
  - {name: kd, lower: 1e5, upper: 1e6}
  - {name: ffr_max, levels: [10, 50, 100]}
scenarios:
  - {name: cleat, duration: 1, sample_rate: 1000, speed: 16.7, excitation: {type: cleat, parameters: {height: 0.03, length: 0.4}}}
objectives:
  - {name: harsh, metric: {scenario: cleat, output: body_acc, kind: psd_band, f_low: 20, f_high: 50}}
  - {name: p2p, metric: {scenario: cleat, output: body_acc, kind: peak_to_peak, t_end: 0.5}}
algorithm: {miga: {islands: 2, subpopulation_size: 4, generations: 2}}
max_evaluations: 100
