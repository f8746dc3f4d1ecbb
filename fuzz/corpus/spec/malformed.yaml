name: x
model: {topology: zdt1
