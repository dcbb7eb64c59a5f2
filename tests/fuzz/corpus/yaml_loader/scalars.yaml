a: 3
b: -4
c: +5
d: 2.5
e: 1e-3
f: .inf
g: -.inf
h: .nan
i: true
j: False
k: ~
l: "quoted"
m: |
  block
  text
