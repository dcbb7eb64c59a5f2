name: x
model: {plugin: pd, mesh: {generate: rectangle, size: [0.1, 0.1], spacing: 0.01}}
stop: {loss_below: 1.0e-6}
