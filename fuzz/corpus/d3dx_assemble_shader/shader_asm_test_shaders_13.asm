ps_1_4
def c0, 1,1,1,1
def c1, 0.5,0.5,0.5,0.5
mul_x4 r1, c0, c0
mul_x4 r1, r1, r1
mul_d8 r0, r1, c1
