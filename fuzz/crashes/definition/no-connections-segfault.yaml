name: m
bodies: [{name: b, mass: 1}]
