ps_3_0
def c223, -1, 1e-3, 3.5e+2, -0.0
defi i15, -5, 7, 255, -255
defb b15, false
mov oC0, c223
