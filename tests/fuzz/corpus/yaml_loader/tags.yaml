a: !!float 3
b: !!str 4
c: !custom 5
