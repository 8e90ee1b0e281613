a.b=[1, 2]
x: 1
list: [{service: a}, b]
