name: square
shape: box
size_m: [0.04, 0.04]
depth_m: 0.03
